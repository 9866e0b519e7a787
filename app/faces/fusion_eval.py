"""Fusion measured: a probe photo, a witness's description, and both fused, on ORL faces.

ORL has faces, not symbolic records. Each ORL person is given a symbolic record drawn by the witness
simulator (``app.evaluation.witnesses.simulate_population``, seeded; person sN gets record N): the
attributes are the simulator's, unrelated to the face in the image (ORL's people were never described
by witnesses), so face and description are independent evidence here, as a photo and a statement
from different sources are. Witnesses: per person, simulated training views (5, "viewed") for the
learned ``witness_model`` and one held-out test view from other witnesses, the same simulator as
``python -m app evaluate``.

Faces: image 1 of each person enrolled (``encoders``, as the service does); probes are images 3, 6 and
9, clean and with part of the face hidden (``degrade``). For each probe: rank-1 and rank-5 of the face
ranking alone (``dlib_resnet_matched``), of the description alone, and fused (``fusion.fuse``, with
``DESCRIPTION_WEIGHT`` and two other weights to show how much it matters). The weight 0.5 was set
before this was first run. Also: the thesis methods on the same probes and the embedding fused with
them (z(face) + 0.25 z(half_pca) + 0.25 z(component_sift), weights set before the run), no description.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import encoders, fusion, matching
from .dataset import load_faceset
from .degrade import degrade
from .locate import locate_face

CONDITIONS = ("clean", "left_hidden", "right_hidden", "eyes_hidden", "lower_hidden", "lowres16")
PROBE_IMAGES = (3, 6, 9)
WEIGHTS = (0.25, fusion.DESCRIPTION_WEIGHT, 1.0)


@dataclass
class FusionReport:
    persons: int
    description_method: str
    rows: list[dict[str, Any]] = field(default_factory=list)

    def format_table(self) -> str:
        head = (f"Fusion on ORL ({self.persons} persons, image 1 enrolled, probes images "
                f"{', '.join(map(str, PROBE_IMAGES))}; descriptions: simulated witnesses, {self.description_method}); "
                "rank-1 / rank-5 %")
        cols = ["face", "description"] + [f"fused w={w:g}" for w in WEIGHTS] + ["half_pca", "component_sift",
                                                                              "face+thesis"]
        lines = [head, f"{'condition':<14}" + "".join(f"{c:>16}" for c in cols)]
        for row in self.rows:
            cells = "".join(f"{row[c][0]:>8.1f} /{row[c][1]:>5.1f} " for c in cols)
            lines.append(f"{row['condition']:<14}{cells}")
        return "\n".join(lines)

    def to_json(self) -> dict[str, Any]:
        return {"persons": self.persons, "description_method": self.description_method, "rows": self.rows}


def _rank_of(scores: np.ndarray, truth: int) -> int:
    return int((scores > scores[truth]).sum()) + 1


def run_fusion_evaluation(root: str | None = None, seed: int = 2121,
                          description_method: str = "witness_model") -> FusionReport:
    from app.evaluation import witnesses
    from app.search.methods import create_method

    faces = load_faceset(root)
    persons = np.unique(faces.persons)
    index = {(int(p), int(n)): i for i, (p, n) in enumerate(zip(faces.persons, faces.numbers, strict=True))}
    photo_ids, person_ids, embeddings, rois, sift = [], [], [], [], []
    for row, person in enumerate(persons):
        found = encoders.find_faces(faces.images[index[(int(person), 1)]])
        encoded = encoders.encode(found.work, found.locations[0])
        photo_ids.append(row)
        person_ids.append(row)
        embeddings.append(encoded["embedding"].matrix)
        rois.append(encoded["roi"].matrix[0])
        windows, start = {}, 0
        for name, count in encoded["sift"].parts:
            windows[name] = encoded["sift"].matrix[start:start + count]
            start += count
        sift.append(windows)
    gallery = matching.FaceGallery.build(photo_ids, person_ids, embeddings, rois, sift)

    population = witnesses.simulate_population(len(persons), seed)
    records = population.gallery()
    method = create_method(description_method)
    method.fit(records, witnesses.simulate_views(population, 5, "viewed", seed=seed + 1).training_views())
    tests = witnesses.simulate_views(population, len(PROBE_IMAGES), "viewed", seed=seed + 2, witness_offset=1000)
    encoded_tests = tests.training_views()
    by_person: dict[int, list[int]] = {}
    for i, p in enumerate(tests.person):
        by_person.setdefault(int(p), []).append(i)

    report = FusionReport(len(persons), description_method)
    for condition in CONDITIONS:
        cols: dict[str, list[int]] = {"face": [], "description": [], **{f"fused w={w:g}": [] for w in WEIGHTS},
                                      "face+thesis": [], "half_pca": [], "component_sift": []}
        for row, person in enumerate(persons):
            for k, number in enumerate(PROBE_IMAGES):
                clean = faces.images[index[(int(person), number)]]
                eyes = locate_face(clean).eyes if condition == "eyes_hidden" else None
                image = degrade(clean, condition, eyes)
                found = encoders.find_faces(image)
                probe = encoders.probe_features(found.work, found.locations[0])
                face = matching.method_scores(gallery, probe, "dlib_resnet_matched")
                view = by_person[row][k]
                ranking = method.rank(records, [encoded_tests.description(view)], limit=len(persons))
                desc = fusion.description_scores(records.ids, ranking, np.asarray(records.ids))
                cols["face"].append(_rank_of(face, row))
                cols["description"].append(_rank_of(desc, row))
                for w in WEIGHTS:
                    cols[f"fused w={w:g}"].append(_rank_of(fusion.fuse(face, desc, w), row))
                # Item 4's idea: the embedding fused with the thesis's half-face and component scores.
                half = matching.method_scores(gallery, probe, "half_pca")
                windows = matching.method_scores(gallery, probe, "component_sift")
                cols["half_pca"].append(_rank_of(half, row))
                cols["component_sift"].append(_rank_of(windows, row))
                both = fusion.zscore(face) + 0.25 * fusion.zscore(half) + 0.25 * fusion.zscore(windows)
                cols["face+thesis"].append(_rank_of(both, row))
        report.rows.append({"condition": condition, "probes": len(cols["face"]),
                            **{c: (100 * float(np.mean(np.array(r) == 1)), 100 * float(np.mean(np.array(r) <= 5)))
                               for c, r in cols.items()}})
    return report

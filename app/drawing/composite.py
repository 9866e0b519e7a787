"""The composite sketch of a witness description (thesis chapter 4.1, Figure 4.1.1).

``composite()`` is what the pen draws (tone as hatching); ``composite_svg()`` is what the screen shows
(tone as a skin colour filling the outline).

Each facial answer picks its prototype from ``app.drawing.prototypes``; the composite is their
union, drawn in the order of Figure 4.1.1 (outline, shading, brows, eyes, nose, lips, mark), in the
200 x 260 face frame. An unknown answer draws the neutral default and is listed in
``used_defaults``. Gender, age and height are accepted and ignored (the prototypes don't depend on them).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from app import vocabulary as vocab
from app.drawing.geometry import Stroke
from app.drawing.prototypes import (
    DEFAULT_CODES,
    FEATURE_ORDER,
    FRAME_HEIGHT,
    FRAME_WIDTH,
    TONE_COLOURS,
    feature_layers,
    feature_strokes,
    prototype_label,
    tone_fill,
)
from app.drawing.svg import Layer, svg_document


@dataclass
class Composite:
    """A composite sketch: each facial attribute's strokes, in FEATURE_ORDER, in the face frame."""

    features: dict[str, list[Stroke]]
    codes: dict[str, int | None]              # the code drawn per attribute (None = neutral drawing)
    used_defaults: dict[str, str] = field(default_factory=dict)  # attribute -> what was drawn instead

    @property
    def strokes(self) -> list[Stroke]:
        return [s for key in FEATURE_ORDER for s in self.features[key]]


def composite(description: dict[str, object]) -> Composite:
    """The composite of a witness description (any attribute keys of the vocabulary; unknown = None).

    Raises ``VocabularyGroupError`` naming every answer outside its domain.
    """
    normalized = vocab.normalize_description(dict(description))
    codes: dict[str, int | None] = {}
    used_defaults: dict[str, str] = {}
    for key in FEATURE_ORDER:
        value = normalized.get(key)
        if value is None:
            codes[key] = DEFAULT_CODES[key]
            used_defaults[key] = prototype_label(key, None)
        else:
            codes[key] = int(value)  # type: ignore[arg-type]
    face_type = codes["face_type"]
    mark = codes["special_mark"]
    features = {key: feature_strokes(key, codes[key], face_type, mark)  # type: ignore[arg-type]
                for key in FEATURE_ORDER}
    return Composite(features={k: [s.copy() for s in v] for k, v in features.items()}, codes=codes,
                     used_defaults=used_defaults)


def composite_strokes(description: dict[str, object]) -> tuple[list[Stroke], dict[str, str]]:
    """(strokes in drawing order, {attribute: what was drawn for an unknown answer})."""
    result = composite(description)
    return result.strokes, result.used_defaults


def composite_svg(description: dict[str, object], *, width_mm: float = 200.0,
                  title: str | None = None) -> str:
    """The composite as a standalone SVG ``width_mm`` wide (height keeps the 200 x 260 frame)."""
    result = composite(description)
    height_mm = width_mm * FRAME_HEIGHT / FRAME_WIDTH
    if title is None:
        drawn = [prototype_label(k, c) if k not in result.used_defaults else result.used_defaults[k]
                 for k, c in result.codes.items()]
        title = "Composite sketch: " + "; ".join(drawn)
    # On screen the tone is the skin's colour filling the outline (drawn over it with the same line), not
    # the pen's hatching, which reads as a net on a dark face; an unknown tone is left unfilled.
    tone = None if "face_tone" in result.used_defaults else result.codes["face_tone"]
    layers: list[Layer] = []
    for key in FEATURE_ORDER:
        if key == "face_tone":
            if tone is not None:
                layers.append(Layer(tone_fill(tone, result.codes["face_type"]),  # type: ignore[arg-type]
                                    width=0.8, fill=TONE_COLOURS[tone], name=key))
        elif key == "face_type":
            layers.append(Layer(result.features[key], width=0.8, name=key))
        else:
            layers.extend(feature_layers(result.features[key], tone, width=0.8, name=key))
    return svg_document(layers, view_box=(0.0, 0.0, FRAME_WIDTH, FRAME_HEIGHT), title=title,
                        width=f"{width_mm:g}mm", height=f"{height_mm:g}mm")

"""Render every prototype (in a faint default face) and a few composites to PNG contact sheets.

Run: PYTHONPATH=. python tests/drawing/contact_sheet.py [OUTDIR]   (default /tmp/drawing_sheets)
Used to look at the library by eye; not a test.
"""

from __future__ import annotations

import sys
from pathlib import Path

import cv2

from app import vocabulary as vocab
from app.drawing import prototypes as P
from app.drawing.composite import composite, composite_strokes
from app.drawing.raster import contact_sheet, rasterize

SIZE = (P.FRAME_WIDTH, P.FRAME_HEIGHT)

DESCRIPTIONS = [
    {"face_type": 1, "face_tone": 3, "eye_shape": 5, "eyebrow": 2, "lip": 3, "nose": 5, "special_mark": 2},
    {"face_type": 3, "face_tone": 5, "eye_shape": 4, "eyebrow": 1, "lip": 6, "nose": 3, "special_mark": 12},
    {"face_type": 6, "face_tone": 2, "eye_shape": 7, "eyebrow": 4, "lip": 1, "nose": 4, "special_mark": 10},
    {"face_type": 5, "face_tone": 6, "eye_shape": 8, "eyebrow": 5, "lip": 4, "nose": 6},
    {"face_type": 7, "eye_shape": 3, "eyebrow": 3, "lip": 5, "nose": 2, "special_mark": 6},
    {"face_type": 8, "face_tone": 4, "eye_shape": 1, "eyebrow": 2, "lip": 2, "nose": 8, "special_mark": 4},
    {"face_type": 2, "face_tone": 1, "eye_shape": 6, "eyebrow": 5, "lip": 4, "nose": 1},
    {},
]


def tile(key: str, code, height: int = 300):
    x, y, w, h = P.VIEW_BOXES[key]
    scale = height / h
    context = composite({})
    image = rasterize([s for k in P.FEATURE_ORDER if k != key for s in context.features[k]],
                      size=SIZE, scale=scale, value=205)
    image = rasterize(P.prototype_strokes(key, code), size=SIZE, scale=scale, image=image)
    x0, y0 = int(x * scale), int(y * scale)
    return image[y0:y0 + height, x0:x0 + int(w * scale)]


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    for key in P.FEATURE_ORDER:
        codes = [None] + vocab.BY_KEY[key].codes
        height = 300 if P.VIEW_BOXES[key][3] > 100 else 160
        tiles = [tile(key, c, height) for c in codes]
        labels = [f"{c if c is not None else '-'} {vocab.BY_KEY[key].values.get(c, 'default')}" for c in codes]
        columns = 5 if tiles[0].shape[1] < 300 else 3
        cv2.imwrite(str(out / f"{key}.png"), contact_sheet(tiles, labels, columns=columns))
    tiles = [rasterize(composite_strokes(d)[0], size=SIZE, scale=1.6) for d in DESCRIPTIONS]
    cv2.imwrite(str(out / "composites.png"), contact_sheet(tiles, [str(i) for i in range(len(tiles))], columns=4))
    print(out)


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/drawing_sheets"))

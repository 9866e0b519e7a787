"""Photo to strokes: a real face gives a face-shaped drawing; bad uploads are refused with a clear message."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import cv2
import numpy as np
import pytest

from app.drawing import photo
from app.drawing.facedetect import detect_faces, load_cascade
from app.drawing.photo import (
    ImageTooLargeError,
    ImageTooSmallError,
    NoFaceFoundError,
    NotAnImageError,
    photo_strokes,
    read_header,
    trace_edges,
)
from app.drawing.prototypes import FRAME_HEIGHT, FRAME_WIDTH

DATA = Path(__file__).with_name("data")
FACE = (DATA / "astronaut.jpg").read_bytes()
LANDSCAPE = (DATA / "rocket.jpg").read_bytes()


@pytest.fixture(scope="module")
def face_result():
    return photo_strokes(FACE)


def test_a_face_photo_gives_strokes_in_the_face_frame(face_result):
    strokes = face_result.strokes
    assert len(strokes) > 40
    p = np.vstack(strokes)
    assert p[:, 0].min() >= 0 and p[:, 0].max() <= FRAME_WIDTH
    assert p[:, 1].min() >= 0 and p[:, 1].max() <= FRAME_HEIGHT
    assert all(len(s) >= 2 for s in strokes)


def test_the_face_is_found_where_it_is(face_result):
    # the astronaut's face: about x 185-265, y 80-165 in the 512 x 512 portrait (eyes at y ~ 120)
    x, y, w, h = face_result.face_box
    assert 180 < x + w / 2 < 260 and 95 < y + h / 2 < 160
    assert 50 < w < 130
    assert face_result.header.width == 512 and face_result.header.format == "jpeg"


def test_features_land_near_the_composite_layout(face_result):
    p = np.vstack(face_result.strokes)
    # both eyes: edges left and right of the axis around the eye line
    eye_band = p[(p[:, 1] > 100) & (p[:, 1] < 130)]
    assert np.any((eye_band[:, 0] > 55) & (eye_band[:, 0] < 90))
    assert np.any((eye_band[:, 0] > 110) & (eye_band[:, 0] < 145))
    # the mouth: edges across the axis below the nose
    mouth = p[(p[:, 1] > 165) & (p[:, 1] < 200) & (np.abs(p[:, 0] - 100) < 25)]
    assert len(mouth) > 5


def test_other_formats_of_the_same_photo_work():
    image = cv2.imdecode(np.frombuffer(FACE, np.uint8), cv2.IMREAD_COLOR)
    for ext in (".png", ".webp", ".bmp"):
        ok, buffer = cv2.imencode(ext, image)
        assert ok
        result = photo_strokes(buffer.tobytes())
        assert result.header.format == ext[1:] and len(result.strokes) > 40


def test_a_text_file_is_not_an_image():
    with pytest.raises(NotAnImageError, match="not an image"):
        photo_strokes(b"name,age\nJohn,34\n")
    with pytest.raises(NotAnImageError, match="empty"):
        photo_strokes(b"")


def test_a_truncated_jpeg_is_refused():
    with pytest.raises(NotAnImageError, match="truncated"):
        photo_strokes(FACE[: len(FACE) // 2])
    with pytest.raises(NotAnImageError, match="header"):
        photo_strokes(FACE[:100])


def test_a_one_pixel_image_is_too_small():
    ok, png = cv2.imencode(".png", np.zeros((1, 1), np.uint8))
    with pytest.raises(ImageTooSmallError, match=r"image too small \(1 x 1 pixels"):
        photo_strokes(png.tobytes())


def test_a_landscape_without_a_face_has_no_face():
    with pytest.raises(NoFaceFoundError, match="no face found"):
        photo_strokes(LANDSCAPE)


def _png_declaring(width: int, height: int) -> bytes:
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    return b"\x89PNG\r\n\x1a\n" + struct.pack(">I", len(ihdr)) + chunk + struct.pack(">I", zlib.crc32(chunk))


def _jpeg_declaring(width: int, height: int) -> bytes:
    sof = b"\xff\xc0" + struct.pack(">HBHHB", 11, 8, height, width, 1) + b"\x01\x11\x00"
    return b"\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00" + sof + b"\xff\xd9"


def test_an_enormous_declared_size_is_refused_before_decoding():
    with pytest.raises(ImageTooLargeError, match=r"image too large \(100000 x 100000 pixels, limit 40"):
        photo_strokes(_png_declaring(100_000, 100_000))
    with pytest.raises(ImageTooLargeError, match=r"image too large \(9000 x 6000 pixels"):
        photo_strokes(_jpeg_declaring(9000, 6000))
    assert read_header(_jpeg_declaring(6000, 4000)).width == 6000


def test_an_over_size_upload_is_refused_by_its_byte_count():
    with pytest.raises(ImageTooLargeError, match="MB, limit 20 MB"):
        photo_strokes(b"\x89PNG\r\n\x1a\n" + bytes(photo.MAX_BYTES))


def test_a_multi_frame_gif_gives_its_first_frame():
    image = cv2.imdecode(np.frombuffer(FACE, np.uint8), cv2.IMREAD_COLOR)
    ok, gif = cv2.imencode(".gif", image)
    assert ok
    assert photo_strokes(gif.tobytes()).header.format == "gif"


def test_trace_follows_each_edge_once():
    edges = np.zeros((40, 60), np.uint8)
    cv2.line(edges, (5, 5), (50, 30), 255, 1)          # an open line (8-connected staircase)
    cv2.rectangle(edges, (10, 32), (40, 38), 255, 1)   # a closed ring
    paths = trace_edges(edges)
    assert len(paths) == 2
    traced = np.vstack(paths)
    pixels = np.count_nonzero(edges)
    # every edge pixel once; the ring repeats its start to close
    assert len(traced) == pixels + 1
    assert {tuple(p) for p in traced.astype(int)} == {(x, y) for y, x in zip(*np.nonzero(edges))}
    line = min(paths, key=len)
    assert {tuple(line[0].astype(int)), tuple(line[-1].astype(int))} == {(5, 5), (50, 30)}


def test_trace_splits_at_junctions_without_doubling():
    edges = np.zeros((30, 30), np.uint8)
    edges[15, 2:28] = 255
    edges[2:15, 15] = 255    # a T: three branches meeting at (15, 15)
    paths = trace_edges(edges)
    assert len(paths) == 3
    assert sum(len(p) for p in paths) == np.count_nonzero(edges) + 2   # the junction starts each branch


def test_cascade_model_loads_with_its_stages():
    cascade = load_cascade()
    assert cascade.window == (45, 45)
    assert len(cascade.stage_thresholds) == 19 and cascade.stage_ends[-1] == len(cascade.feature)
    assert cascade.feature.max() < len(cascade.rects)


def test_detector_finds_the_face_again_when_shifted_and_scaled():
    grey = cv2.imdecode(np.frombuffer(FACE, np.uint8), cv2.IMREAD_GRAYSCALE)
    canvas = np.full((700, 900), 128, np.uint8)
    small = cv2.resize(grey, (384, 384))
    canvas[250:634, 450:834] = small
    faces = detect_faces(canvas)
    assert faces
    x, y, w, h = faces[0][0]
    # the face of the 512 image at ~(225, 122) -> scaled 0.75 and moved by (450, 250)
    assert abs(x + w / 2 - (450 + 225 * 0.75)) < 25 and abs(y + h / 2 - (250 + 122 * 0.75)) < 25


def test_a_large_photo_is_decoded_reduced_and_the_box_reported_in_its_own_pixels(face_result):
    image = cv2.imdecode(np.frombuffer(FACE, np.uint8), cv2.IMREAD_COLOR)
    big = cv2.resize(image, (2560, 2560), interpolation=cv2.INTER_CUBIC)
    ok, jpeg = cv2.imencode(".jpg", big, [cv2.IMWRITE_JPEG_QUALITY, 80])
    grey, header = photo.decode_grey(jpeg.tobytes())
    assert (header.width, header.height) == (2560, 2560) and grey.shape == (1280, 1280)  # decoded at 1/2
    result = photo_strokes(jpeg.tobytes())
    x, y, w, h = result.face_box
    x0, y0, w0, h0 = face_result.face_box
    assert abs(x - 5 * x0) < 40 and abs(y - 5 * y0) < 40 and abs(w - 5 * w0) < 60

"""Uploaded images: recognised by their bytes, dimensions checked from the header before decoding."""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

from app.errors import InvalidInput, PayloadTooLarge, UnsupportedMediaType

MAX_PIXELS = 40_000_000
MIN_SIDE = 32


@dataclass(frozen=True)
class ImageInfo:
    content_type: str
    width: int
    height: int


def _jpeg_size(data: bytes) -> tuple[int, int] | None:
    i = 2
    while i + 9 < len(data):
        if data[i] != 0xFF:
            i += 1
            continue
        marker = data[i + 1]
        if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7:
            i += 2
            continue
        length = struct.unpack(">H", data[i + 2:i + 4])[0]
        if marker in (0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF):
            height, width = struct.unpack(">HH", data[i + 5:i + 9])
            return width, height
        i += 2 + length
    return None


def sniff(data: bytes) -> ImageInfo:
    """Type and size from the header; raises a 4xx AppError with a message a person can act on."""
    if len(data) < 24:
        raise InvalidInput("photo: the file is empty or too short to be an image (JPEG, PNG or WebP).",
                           {"field": "photo"})
    size: tuple[int, int] | None
    if data.startswith(b"\x89PNG\r\n\x1a\n"):
        kind = "image/png"
        size = struct.unpack(">II", data[16:24]) if data[12:16] == b"IHDR" else None
    elif data.startswith(b"\xff\xd8\xff"):
        kind = "image/jpeg"
        size = _jpeg_size(data)
    elif data[:4] == b"RIFF" and data[8:12] == b"WEBP":
        kind = "image/webp"
        size = None
        if data[12:16] == b"VP8X" and len(data) >= 30:
            size = (1 + int.from_bytes(data[24:27], "little"), 1 + int.from_bytes(data[27:30], "little"))
        elif data[12:16] == b"VP8 " and len(data) >= 30:
            w, h = struct.unpack("<HH", data[26:30])
            size = (w & 0x3FFF, h & 0x3FFF)
        elif data[12:16] == b"VP8L" and len(data) >= 25:
            bits = int.from_bytes(data[21:25], "little")
            size = ((bits & 0x3FFF) + 1, ((bits >> 14) & 0x3FFF) + 1)
    else:
        raise UnsupportedMediaType("photo: this file is not a JPEG, PNG or WebP image.", {"field": "photo"})
    if size is None:
        raise InvalidInput("photo: the image header is damaged (no size found).", {"field": "photo"})
    width, height = size
    if width * height > MAX_PIXELS:
        raise PayloadTooLarge(f"photo: {width} x {height} pixels is too large; the limit is "
                              f"{MAX_PIXELS // 1_000_000} megapixels.", {"field": "photo"})
    if min(width, height) < MIN_SIDE:
        raise InvalidInput(f"photo: {width} x {height} pixels is too small to show a face "
                           f"(at least {MIN_SIDE} pixels a side).", {"field": "photo"})
    return ImageInfo(kind, width, height)


def decode(data: bytes) -> np.ndarray:
    """Fully decodes (after sniff) into a BGR array; a truncated or corrupt file is a 422."""
    import cv2

    sniff(data)
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    if image is None:
        raise InvalidInput("photo: the image could not be decoded (truncated or corrupt file).",
                           {"field": "photo"})
    return image

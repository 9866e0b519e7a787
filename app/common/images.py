"""Uploaded record photos: checked by app.drawing.photo's header reader (one reader for every upload),
answered as HTTP errors a person can act on."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.drawing import photo as images
from app.errors import InvalidInput, PayloadTooLarge, UnsupportedMediaType

SERVABLE = {"jpeg": "image/jpeg", "png": "image/png", "webp": "image/webp"}  # what browsers show


@dataclass(frozen=True)
class ImageInfo:
    content_type: str
    width: int
    height: int


def sniff(data: bytes) -> ImageInfo:
    """Type and size from the header, before any decoding; raises a 4xx AppError."""
    try:
        header = images.read_header(data)
        images.check_complete(data, header)
    except images.ImageTooLargeError as error:
        raise PayloadTooLarge(f"photo: {error}", {"field": "photo"}) from None
    except images.UnknownFormatError:
        raise UnsupportedMediaType("photo: this file is not a JPEG, PNG or WebP image.",
                                   {"field": "photo"}) from None
    except images.PhotoError as error:
        raise InvalidInput(f"photo: {error}", {"field": "photo"}) from None
    if header.format not in SERVABLE:
        raise UnsupportedMediaType(f"photo: a {header.format.upper()} file; store photos as JPEG, PNG or WebP.",
                                   {"field": "photo"})
    return ImageInfo(SERVABLE[header.format], header.width, header.height)


def decode(data: bytes) -> np.ndarray:
    """Fully decodes (after sniff) into a BGR array; a corrupt file is a 422."""
    import cv2

    sniff(data)
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    if image is None:
        raise InvalidInput("photo: the image could not be decoded (corrupt file).", {"field": "photo"})
    return image

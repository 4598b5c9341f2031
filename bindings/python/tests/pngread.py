"""Reads PNGs with libpng's simplified API through ctypes: a decoder independent of rvk/_png.py."""

import ctypes
import ctypes.util

FORMAT_GRAY, FORMAT_RGB = 0, 2  # PNG_FORMAT_GRAY, PNG_FORMAT_RGB


class _Image(ctypes.Structure):  # png_image (png.h, libpng 1.6)
    _fields_ = [("opaque", ctypes.c_void_p), ("version", ctypes.c_uint32), ("width", ctypes.c_uint32),
                ("height", ctypes.c_uint32), ("format", ctypes.c_uint32), ("flags", ctypes.c_uint32),
                ("colormap_entries", ctypes.c_uint32), ("warning_or_error", ctypes.c_uint32),
                ("message", ctypes.c_char * 64)]


def _lib():
    name = ctypes.util.find_library("png16") or ctypes.util.find_library("png")
    return ctypes.CDLL(name) if name else None


LIBPNG = _lib()


def read_png(path):
    """(width, height, 'gray' or 'rgb', pixel bytes) of an 8-bit gray or RGB PNG."""
    img = _Image(version=1)
    if not LIBPNG.png_image_begin_read_from_file(ctypes.byref(img), str(path).encode()):
        raise ValueError("libpng: %s" % img.message.decode())
    kind = {FORMAT_GRAY: "gray", FORMAT_RGB: "rgb"}.get(img.format)
    if kind is None:
        LIBPNG.png_image_free(ctypes.byref(img))
        raise ValueError("unexpected PNG format %d" % img.format)
    row = img.width * (1 if kind == "gray" else 3)
    buf = ctypes.create_string_buffer(row * img.height)
    if not LIBPNG.png_image_finish_read(ctypes.byref(img), None, buf, ctypes.c_int32(row), None):
        raise ValueError("libpng: %s" % img.message.decode())
    return img.width, img.height, kind, buf.raw

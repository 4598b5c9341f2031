"""rvk.HclTable and rvk.hcl_planes: the HCL colourfulness look-up table (SPEC §2).

A table maps every (Y, U, V) to a class id 0 ... 15: the id of the first class (hue H,
colourfulness C and lightness L boxes, tested in order) that contains the colour of its cell
centre, 0 if none. It is built once (rvk_hcl_table_build, threaded, the only rvk call that
allocates) and applied per frame (rvk_hcl_apply: one byte look-up per pixel).

    table = rvk.HclTable.build()                     # default classes, 8/8/8 bits (16 MiB)
    cls = table.apply(frame)                          # (H, W) uint8 class ids
    data = table.save()                               # versioned, CRC-checked bytes
    same = rvk.HclTable.load(data)
    planes = rvk.hcl_planes(frame)                    # {"h", "c", "l"}: (H, W) uint8 each
"""

import ctypes
import errno
import os
import stat
import tempfile
import operator
from collections.abc import Mapping

from . import _capi
from ._arrays import Exports, int32, new_plane, new_planes, np, plane_in, plane_out
from ._capi import Error, HclClass, HclClasses, lib
from .split import format_code, output_names

PLANES = ("h", "c", "l")  # in the C function's argument order
_PLANE_SLOT = {name: 2 * i for i, name in enumerate(PLANES)}
DEFAULT_BITS = (8, 8, 8)
_OVERHEAD = 128  # bytes of the save format besides the cells (rvk.h)
_MAX_CELLS = 1 << 24


def _hcl_class(item, arg):
    """One class from an rvk.HclClass, a mapping of its fields or a 7-sequence."""
    try:
        if isinstance(item, HclClass):
            return HclClass(*item.as_tuple())
        if isinstance(item, Mapping):
            unknown = [k for k in item if k not in HclClass.FIELDS]
            if unknown:
                raise TypeError("unknown field(s) %s (fields: %s)" % (", ".join(map(repr, unknown)),
                                                                    ", ".join(HclClass.FIELDS)))
            if "id" not in item:
                raise TypeError("the field 'id' is required")
            return HclClass(**item)
        if isinstance(item, (str, bytes, bytearray)):
            fields = None
        else:
            try:
                fields = tuple(item)
            except TypeError:
                fields = None
        if fields is None:
            raise TypeError("expected an rvk.HclClass, a dict of its fields or a tuple (id, h_min, "
                            "h_max, c_min, c_max, l_min, l_max), got %s" % type(item).__name__)
        if len(fields) != 7:
            raise ValueError("expected 7 values (id, h_min, h_max, c_min, c_max, l_min, l_max), "
                             "got %d" % len(fields))
        return HclClass(*fields)
    except (TypeError, ValueError) as e:
        raise type(e)("%s: %s" % (arg, e)) from None


def class_set(classes, arg="classes"):
    """An rvk_hcl_classes (HclClasses) struct, a private copy, from the `classes` argument:
    None (the library's default set), an HclClasses struct, or a sequence of up to 15 classes
    (rvk.HclClass, a dict of its fields, or a 7-tuple (id, h_min, h_max, c_min, c_max, l_min,
    l_max))."""
    if classes is None:
        return HclClasses()
    if isinstance(classes, HclClasses):
        return HclClasses.from_buffer_copy(classes)
    if isinstance(classes, (HclClass, Mapping, str, bytes, bytearray)):
        raise TypeError("%s: expected a sequence of classes (put a single one in a list), None or "
                        "rvk.HclClasses, got %s" % (arg, type(classes).__name__))
    try:
        items = list(classes)
    except TypeError:
        raise TypeError("%s: expected a sequence of classes, None or rvk.HclClasses, got %s"
                        % (arg, type(classes).__name__)) from None
    if len(items) > _capi.RVK_HCL_MAX_CLASSES:
        raise ValueError("%s: at most %d classes, got %d" % (arg, _capi.RVK_HCL_MAX_CLASSES, len(items)))
    cs = HclClasses()
    cs.count = len(items)
    for i in range(_capi.RVK_HCL_MAX_CLASSES):
        if i < len(items):
            cs.classes[i] = _hcl_class(items[i], "%s[%d]" % (arg, i))
        else:  # entries beyond count are ignored; zero them anyway
            cs.classes[i] = HclClass(0, 0, 0, 0, 0, 0, 0)
    return cs


def _bits(bits):
    """(bits_y, bits_u, bits_v) from an int (all three) or a 3-sequence of ints."""
    if isinstance(bits, (str, bytes)):
        raise TypeError("bits: expected an int or (bits_y, bits_u, bits_v), got %s" % type(bits).__name__)
    try:
        b = operator.index(bits)  # one int for all three (a 3-element array is a sequence)
    except TypeError:
        pass
    else:
        b = int32(b, "bits")
        return (b, b, b)
    try:
        values = tuple(bits)
    except TypeError:
        raise TypeError("bits: expected an int or (bits_y, bits_u, bits_v), got %s"
                        % type(bits).__name__) from None
    if len(values) != 3:
        raise ValueError("bits: expected 3 values (bits_y, bits_u, bits_v), got %d" % len(values))
    return tuple(int32(v, "bits[%d]" % i) for i, v in enumerate(values))


def _table_size(bits):
    n = ctypes.c_int64()
    _capi.check(lib.rvk_hcl_table_size(bits[0], bits[1], bits[2], ctypes.byref(n)), "rvk_hcl_table_size")
    return n.value


# A bytes object is filled in place before anyone else sees it (what the C API's
# PyBytes_FromStringAndSize(NULL, n) is for): save() then needs no 16 MiB staging copy.
_new_bytes_c = ctypes.pythonapi.PyBytes_FromStringAndSize
_new_bytes_c.argtypes, _new_bytes_c.restype = (ctypes.c_void_p, ctypes.c_ssize_t), ctypes.py_object
_bytes_ptr = ctypes.pythonapi.PyBytes_AsString
_bytes_ptr.argtypes, _bytes_ptr.restype = (ctypes.py_object,), ctypes.c_void_p


def _new_bytes(n):
    return _new_bytes_c(None, n)


def _new_cells(n):
    """(object, address) of n writable bytes the table will own."""
    if np is not None:
        a = np.empty(n, np.uint8)
        return a, a.__array_interface__["data"][0]
    b = bytearray(n)
    return b, ctypes.addressof((ctypes.c_char * n).from_buffer(b))



def _umask():
    """The process's umask without changing it (os.umask would, for every thread): Linux's
    /proc/self/status; 0o022 where that is not readable."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    return 0o022


class HclTable:
    """An HCL class table: 2^(bits_y + bits_u + bits_v) cells of one class id each, the bit
    widths, and the class set it was built from (or loaded with). Immutable: build() and load()
    make new tables; apply() may be called from several threads at once.

    Cell of (Y, U, V): ((Y >> (8 - by)) << (bu + bv)) | ((U >> (8 - bu)) << bv) | (V >> (8 - bv)).
    """

    __slots__ = ("_cells", "_ptr", "_bits", "_cs", "__weakref__")

    def __init__(self, *args, **kwargs):
        raise TypeError("use rvk.HclTable.build(classes, bits, threads) or rvk.HclTable.load(data)")

    @classmethod
    def _make(cls, cells, ptr, bits, cs):
        self = object.__new__(cls)
        if np is not None:
            cells.flags.writeable = False
        self._cells, self._ptr, self._bits, self._cs = cells, ptr, bits, cs
        return self

    @classmethod
    def build(cls, classes=None, bits=DEFAULT_BITS, threads=0):
        """Builds a table (rvk_hcl_table_build).

        classes  None: the library's default set (rvk.HCL_CLASS_WHITE, _BLACK, _FIELD, _ORANGE,
                 _YELLOW, in that order); or a sequence of up to 15 classes, tested in order
                 (first match wins), each an rvk.HclClass, a dict of its fields (id required;
                 missing bounds default to the full range 0 ... 255) or a tuple (id, h_min,
                 h_max, c_min, c_max, l_min, l_max); or an rvk.HclClasses struct.
        bits     (bits_y, bits_u, bits_v), each 1 ... 8 with sum <= 24, or one int for all
                 three; (8, 8, 8), the default, gives every colour its own cell (16 MiB).
        threads  worker threads, 1 ... 64, or 0 = one per online core (the GIL is released).
        Raises TypeError / ValueError for arguments of the wrong kind (naming them), rvk.Error
        for a C status: RVK_ERR_BAD_PARAM for bit widths, an id outside 1 ... 15, a bound outside
        0 ... 255, c_min > c_max, l_min > l_max, or threads outside 0 ... 64.
        """
        cs = class_set(classes)
        b = _bits(bits)
        t = int32(threads, "threads")
        n = _table_size(b)
        cells, ptr = _new_cells(n)
        _capi.check(lib.rvk_hcl_table_build(ctypes.byref(cs), b[0], b[1], b[2], t, ptr, n),
                    "rvk_hcl_table_build")
        return cls._make(cells, ptr, b, cs)

    @classmethod
    def load(cls, data):
        """A table from the bytes save() (or rvk_hcl_table_save) wrote: any bytes-like object
        holding exactly those bytes. rvk.Error RVK_ERR_INCOMPATIBLE_DATA if it does not start
        with the "RVKHCL" magic or has another format version, RVK_ERR_CORRUPT_DATA for a wrong
        length, a checksum mismatch or a field out of range (nothing is built then)."""
        exports = Exports()
        try:
            buf, nbytes = exports.get(data, "data", False)
            cs = HclClasses()
            by, bu, bv = ctypes.c_int32(), ctypes.c_int32(), ctypes.c_int32()
            refs = (ctypes.byref(cs), ctypes.byref(by), ctypes.byref(bu), ctypes.byref(bv))
            # A valid buffer holds 2^k cells after the 128 bytes of the format: then one call
            # parses, checks and copies. Otherwise query first (no allocation for a bad size).
            n = nbytes - _OVERHEAD
            if 0 < n <= _MAX_CELLS and n & (n - 1) == 0:
                cells, ptr = _new_cells(n)
                _capi.check(lib.rvk_hcl_table_load(buf, nbytes, *refs, ptr, n), "rvk_hcl_table_load")
            else:
                _capi.check(lib.rvk_hcl_table_load(buf, nbytes, *refs, None, 0), "rvk_hcl_table_load")
                n = _table_size((by.value, bu.value, bv.value))
                cells, ptr = _new_cells(n)
                _capi.check(lib.rvk_hcl_table_load(buf, nbytes, None, None, None, None, ptr, n),
                            "rvk_hcl_table_load")
            b = (by.value, bu.value, bv.value)
        finally:
            exports.release()
        return cls._make(cells, ptr, b, cs)

    @classmethod
    def load_file(cls, path):
        """load() of the bytes of a file save_file() (or save()) wrote; FileNotFoundError if
        there is no such file, OSError if it cannot be read or is not a regular file (opened
        non-blocking, so a FIFO or device never blocks the call; at most the largest table's
        size is read), rvk.Error as load()."""
        path = os.fspath(path)
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
        try:
            if not stat.S_ISREG(os.fstat(fd).st_mode):
                raise OSError(errno.EINVAL, "not a regular file", path)
            os.set_blocking(fd, True)
            limit = _OVERHEAD + (1 << 24) + 1  # the largest table, and one byte to see a longer file
            chunks, got = [], 0
            while got < limit:
                chunk = os.read(fd, limit - got)
                if not chunk:
                    break
                chunks.append(chunk)
                got += len(chunk)
        finally:
            os.close(fd)
        return cls.load(b"".join(chunks))

    def save_file(self, path):
        """save() into a file, as BallTable.save_file writes: through a new, uniquely named
        temporary in path's directory (created exclusively, so never through a planted file or
        symlink), fsync'ed and renamed over path, so a reader never sees half a table; on a
        failure only that temporary is removed."""
        path = os.fspath(path)
        data = self.save()
        folder = os.path.dirname(path) or "."
        fd, tmp = tempfile.mkstemp(prefix=".rvk-tmp-", dir=folder)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
            os.chmod(tmp, 0o666 & ~_umask())
            os.replace(tmp, path)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise

    def save(self):
        """The table, its bit widths and class set in rvk's versioned, CRC-checked format
        (rvk_hcl_table_save; 128 + len(self) bytes), as bytes."""
        by, bu, bv = self._bits
        n = len(self)
        cs = ctypes.byref(self._cs)
        written = ctypes.c_int64()
        out = _new_bytes(_OVERHEAD + n)  # the size the format documents
        st = lib.rvk_hcl_table_save(cs, by, bu, bv, self._ptr, n, _bytes_ptr(out), len(out),
                                    ctypes.byref(written))
        if st == _capi.RVK_ERR_BUFFER_TOO_SMALL:  # a library whose format is larger: its size
            out = _new_bytes(written.value)
            st = lib.rvk_hcl_table_save(cs, by, bu, bv, self._ptr, n, _bytes_ptr(out), len(out),
                                        ctypes.byref(written))
        _capi.check(st, "rvk_hcl_table_save")
        return out if written.value == len(out) else out[:written.value]

    def apply(self, frame, fmt="yuyv", out=None, *, width=None, height=None, stride=None):
        """The class plane of a packed 4:2:2 frame (rvk_hcl_apply): each pixel's class is the
        cell of its own Y and its pair's U, V.

        frame   numpy uint8 (H, 2W) or (H, W, 2) with contiguous rows and any row stride; or a
                bytes-like object with width=, height= (and stride= for padded rows).
        fmt     'yuyv' (Y0 U Y1 V, the NAO's) or 'uyvy'.
        out     an (H, W) uint8 array (rows may be strided) or a writable bytes-like object of
                W*H bytes to fill instead of allocating.
        Returns `out`, or a new numpy uint8 array (H, W) (a bytearray without numpy).
        Raises TypeError / ValueError for arguments that are not planes, rvk.Error for a C
        status (sizes <= 0, odd width, small strides, unknown format, out overlapping frame).
        """
        fmt_c = format_code(fmt)
        by, bu, bv = self._bits
        exports = Exports()
        try:
            src, src_stride, w, h = plane_in(frame, "frame", 2, width, height, stride, exports)
            if out is None:
                obj, dst, dst_stride = new_plane(w, h, 1)
            else:
                obj = out
                dst, dst_stride = plane_out(out, "out", 1, w, h, exports)
            status = lib.rvk_hcl_apply(src, src_stride, w, h, fmt_c, self._ptr, len(self), by, bu,
                                       bv, dst, dst_stride)
        finally:
            exports.release()
        if status:
            raise Error(status, "rvk_hcl_apply")
        return obj

    @property
    def bits(self):
        """(bits_y, bits_u, bits_v)."""
        return self._bits

    @property
    def classes(self):
        """The class set as a tuple of rvk.HclClass (copies: changing them changes nothing)."""
        return self._cs.entries()

    @property
    def cells(self):
        """The cells, index as in the class docstring: a read-only 1-D numpy uint8 view (no copy)
        of len(self) bytes (reshape to (2**by, 2**bu, 2**bv) to index by Y, U, V cell); a
        read-only memoryview without numpy."""
        if np is not None:
            v = self._cells.view()
            v.flags.writeable = False
            return v
        return memoryview(self._cells).toreadonly()

    def __len__(self):
        return 1 << sum(self._bits)

    def __eq__(self, other):
        if not isinstance(other, HclTable):
            return NotImplemented
        return (self._bits == other._bits and self.classes == other.classes
                and bytes(memoryview(self._cells)) == bytes(memoryview(other._cells)))

    __hash__ = None

    def __reduce__(self):  # pickling goes through the checked file format
        return (HclTable.load, (self.save(),))

    def __repr__(self):
        return "rvk.HclTable(bits=%r, %d classes (ids %s), %d cells)" % (
            self._bits, len(self.classes), ", ".join(str(c.id) for c in self.classes) or "-", len(self))


DEFAULT_PLANES = PLANES


def hcl_planes(frame, fmt="yuyv", outputs=DEFAULT_PLANES, out=None, *, width=None, height=None,
               stride=None):
    """Per-pixel H, C, L planes of a packed 4:2:2 frame (rvk_hcl_planes; each pixel with its
    own Y and its pair's U, V; the exact SPEC §2 formulas), for calibration tools.

    frame, fmt, width, height, stride: as in rvk.split.
    outputs  names among 'h' (hue, 256 = 360 degrees, red 0), 'c' (colourfulness 0 ... 255) and
             'l' (lightness); all three by default, or the keys of `out`.
    out      {name: array} to fill instead of allocating (H x W uint8, writable).
    Returns {name: plane}: numpy uint8 arrays (H, W) (bytearrays of W*H bytes without numpy).
    Raises TypeError / ValueError for arguments that are not planes, rvk.Error for a C status.
    """
    fmt_c = format_code(fmt)
    names = output_names(outputs, out, PLANES, DEFAULT_PLANES)
    exports = Exports()
    try:
        src, src_stride, w, h = plane_in(frame, "frame", 2, width, height, stride, exports)
        dst = [None, 0, None, 0, None, 0]
        result = {}
        fresh = [n for n in names if not out or out.get(n) is None]
        fresh = dict(zip(fresh, new_planes(len(fresh), w, h, 1)))
        for name in names:
            if name in fresh:
                obj, ptr, st = fresh[name]
            else:
                obj = out[name]
                ptr, st = plane_out(obj, "out[%r]" % name, 1, w, h, exports)
            i = _PLANE_SLOT[name]
            dst[i], dst[i + 1] = ptr, st
            result[name] = obj
        status = lib.rvk_hcl_planes(src, src_stride, w, h, fmt_c, *dst)
    finally:
        exports.release()
    if status:
        raise Error(status, "rvk_hcl_planes")
    return result


__all__ = ["DEFAULT_BITS", "HclTable", "hcl_planes"]

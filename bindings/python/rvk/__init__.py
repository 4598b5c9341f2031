"""rvk: robot vision kernels (SIMD image kernels for robot-soccer vision) from Python.

A ctypes binding of librvk's C ABI (include/rvk/rvk.h); pip install builds librvk and ships
it in this package's folder. The library is searched, by absolute paths only, in:
$RVK_LIBRARY (a file, or a folder holding it), this package's folder, the source tree's
build/kernels, the absolute folders of $LD_LIBRARY_PATH, then the loader cache (ldconfig -p);
its ABI version must equal rvk.ABI_VERSION.

    import rvk
    planes = rvk.split(frame)            # frame: numpy uint8 (H, 2W) YUYV
    gray, cls = planes["gray"], planes["class"]
    grad = rvk.cns(gray)                 # (H, W, 2) uint8: gx + 128, gy + 128
    gx, gy = rvk.cns_signed(grad).transpose(2, 0, 1)  # int8, -127 ... 127
    table = rvk.HclTable.build()         # HCL class table, default classes, 8/8/8 bits
    ids = table.apply(frame)             # (H, W) uint8 class ids (rvk.HCL_CLASS_*)

Constants of rvk.h are here without their RVK_ prefix (rvk.CLASS_FIELD, rvk.ISA_AVX2,
rvk.ERR_ODD_WIDTH, ...). numpy is optional: bytes-like frames work without it.
"""

from . import _capi
from ._capi import ABI_VERSION, CnsParams, Error, LibraryError, Rect, SplitParams, UnavailableError
from ._capi import HclClass, HclClasses
from ._core import (abi_version, compiled_isas, get_isa, isa_name, kernel_isas, library_path,
                    selected_isa,
                    set_isa, status_string, supported_isas, version)
from .cns import cns, cns_signed
from .hcl import HclTable, hcl_planes
from .demo import render_demo_frame
from .split import split
from .otsu import (HistogramScratch, OtsuResult, histogram, otsu, otsu_histogram, otsu_plane,
                   otsu_samples)
from ._capi import BallCheckParams, BallGrid
from .ball import (BallCheck, BallTable, BallTableInfo, Camera, ball_check, ball_check_batch,
                   ball_check_camera, ball_check_camera_batch, ball_sample_points)
from ._capi import BallDetectParams, BallFitCameraParams
from .fit import (BallDetection, BallFit, DetectScratch, ball_detect, ball_detect_plan, ball_fit,
                  ball_fit_camera, contour_fit)

for _name, _value in _capi.constants().items():
    globals()[_name[len("RVK_"):]] = _value
del _name, _value

__version__ = version()

__all__ = ["ABI_VERSION", "CnsParams", "Error", "LibraryError", "Rect", "SplitParams",
           "UnavailableError",
           "cns", "cns_signed",
           "HclClass", "HclClasses", "HclTable", "hcl_planes",
           "abi_version", "compiled_isas", "get_isa", "isa_name", "library_path",
           "kernel_isas", "render_demo_frame", "selected_isa", "set_isa", "split", "status_string",
           "supported_isas", "version",
           "HistogramScratch", "OtsuResult", "histogram", "otsu", "otsu_histogram", "otsu_plane",
           "otsu_samples",
           "BallCheck", "BallCheckParams", "BallGrid", "BallTable", "BallTableInfo", "Camera",
           "ball_check", "ball_check_batch", "ball_check_camera", "ball_check_camera_batch",
           "ball_sample_points",
           "BallDetectParams", "BallDetection", "BallFit", "BallFitCameraParams", "DetectScratch",
           "ball_detect", "ball_detect_plan", "ball_fit", "ball_fit_camera", "contour_fit"]

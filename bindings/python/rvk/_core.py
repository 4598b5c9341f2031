"""Version and ISA introspection (rvk_version_string, rvk_isas_*, rvk_set_isa, ...)."""

from . import _capi
from ._arrays import int32
from ._capi import Error, lib

# ISA bits in rank order, with their names.
ISAS = (("portable", _capi.RVK_ISA_PORTABLE), ("ssse3", _capi.RVK_ISA_SSSE3),
        ("avx2", _capi.RVK_ISA_AVX2), ("avx512", _capi.RVK_ISA_AVX512),
        ("neon", _capi.RVK_ISA_NEON))
_ISA_BITS = dict(ISAS, auto=_capi.RVK_ISA_AUTO)
# Kernel ids for selected_isa: "split", "hcl_build", ... from the RVK_KERNEL_* constants.
KERNELS = {k[len("RVK_KERNEL_"):].lower(): v for k, v in _capi.constants().items()
           if k.startswith("RVK_KERNEL_")}


def version():
    """The loaded library's "MAJOR.MINOR.PATCH"."""
    return lib.rvk_version_string().decode()


def abi_version():
    """The loaded library's ABI version (checked at import against rvk.ABI_VERSION)."""
    return lib.rvk_abi_version()


def library_path():
    """The file librvk was loaded from."""
    return _capi.LIBRARY_PATH


def isa_name(isa):
    """'portable', 'ssse3', 'avx2', 'avx512', 'neon', 'auto' or 'unknown' for an RVK_ISA_* value."""
    return lib.rvk_isa_name(int32(isa, "isa")).decode()


def _names(mask):
    return tuple(name for name, bit in ISAS if mask & bit)


def compiled_isas():
    """Names of the ISA paths compiled into the library, e.g. ('portable', 'ssse3', 'avx2')."""
    return _names(lib.rvk_isas_compiled())


def supported_isas():
    """Names of the compiled ISA paths this CPU (and OS) can run."""
    return _names(lib.rvk_isas_supported())


def _isa_code(isa):
    if isa is None:
        return _capi.RVK_ISA_AUTO
    if isinstance(isa, str):
        try:
            return _ISA_BITS[isa.lower()]
        except KeyError:
            raise ValueError("isa: unknown ISA %r (expected one of %s, or None)"
                             % (isa, ", ".join(_ISA_BITS))) from None
    return int32(isa, "isa")


def set_isa(isa):
    """Restricts every kernel to paths no wider than `isa` ('portable', 'ssse3', 'avx2', 'avx512',
    'neon');
    None or 'auto' lifts the restriction. Process-wide (all threads). rvk.Error
    RVK_ERR_UNSUPPORTED_ISA if this CPU or build cannot run it."""
    _capi.check(lib.rvk_set_isa(_isa_code(isa)), "rvk_set_isa")


def get_isa():
    """The current restriction: 'auto' or an ISA name."""
    return isa_name(lib.rvk_get_isa())


def _kernel_code(kernel):
    if isinstance(kernel, str):
        try:
            code = KERNELS[kernel.lower()]
        except KeyError:
            raise ValueError("kernel: unknown kernel %r (expected one of %s)"
                             % (kernel, ", ".join(KERNELS))) from None
        return code
    return int32(kernel, "kernel")


def selected_isa(kernel):
    """The ISA path `kernel` ('split', 'cns', ... or an RVK_KERNEL_* int) would use now."""
    r = lib.rvk_selected_isa(_kernel_code(kernel))
    if r < 0:
        raise Error(r, "rvk_selected_isa")
    return isa_name(r)


def kernel_isas(kernel):
    """Names of the ISA paths `kernel` ('split', 'cns', ... or an RVK_KERNEL_* int) has in this
    build, e.g. ('portable', 'ssse3', 'avx2', 'avx512') (rvk_kernel_isas)."""
    r = lib.rvk_kernel_isas(_kernel_code(kernel))
    if r < 0:
        raise Error(r, "rvk_kernel_isas")
    return _names(r)


def status_string(status):
    """rvk_status_string: "RVK_ERR_ODD_WIDTH: width must be even"."""
    return lib.rvk_status_string(int32(status, "status")).decode()

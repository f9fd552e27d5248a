"""The numerical platform: the libraries' CPU-chosen kernels pinned, and named for the record.

OpenBLAS (NumPy's and SciPy's) and NumPy's own SIMD loops pick their kernels by the processor
at load time, and different kernels round differently in the last bits. A chaotic session
(Setup B's on-line α) turns those bits into other force peaks: the guidelines batch
``m04/B_alpha_H`` made on the machine of earlier sessions and again on an AMD EPYC one gave
the same first peak to 14 digits and a later one 7 % apart; on the EPYC machine alone,
``OPENBLAS_CORETYPE=Sandybridge`` changed it too (docs/tests-ci.md). So :func:`pin` asks both
for the AVX2 level wherever the processor has AVX2 and FMA (every x86-64 machine since 2013):
such machines then compute alike. It must run before NumPy is first imported (``sims`` and
``analysis`` call it on import, the Snakefile for its jobs); the environment's own settings win.

:func:`platform` names what a process actually runs on, for the record kept beside each
committed study outcome (:func:`record`): CI's recheck compares a configuration strictly only
where it was made on the platform at hand.
"""

from __future__ import annotations

import os

#: The settings :func:`pin` makes (chosen: the AVX2 level, the widest that every x86-64 machine
#: with AVX2 and FMA runs; the kernels the machines of this project chose themselves).
PINNED = {
    "OPENBLAS_CORETYPE": "Haswell",
    "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
}
#: The suffix of an outcome's platform record (:func:`record`).
SUFFIX = ".platform"


def pins_here() -> bool:
    """Whether :func:`pin` sets anything on this machine: an x86-64 processor with AVX2 and FMA."""
    if os.uname().machine != "x86_64":
        return False
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    return {"avx2", "fma"} <= flags
    except OSError:
        pass
    return False


def pin() -> None:
    """Set :data:`PINNED` in the environment (unless set already) where the processor is an
    x86-64 one with AVX2 and FMA, so that the process and its children load the same kernels
    on every such machine. Without effect once NumPy is loaded: :func:`platform` then tells."""
    if not pins_here():
        return
    for key, value in PINNED.items():
        os.environ.setdefault(key, value)


def platform() -> str:
    """What decides this process's last bits, in one line: the machine, the C library, each
    OpenBLAS's kernel and the SIMD targets NumPy's loops run (e.g. ``x86_64 glibc-2.36
    openblas:Haswell numpy:X86_V3,baseline(X86_V2)``)."""
    import platform as _platform

    import scipy.linalg  # noqa: F401  (loads SciPy's OpenBLAS beside NumPy's)
    from numpy.lib.introspect import opt_func_info
    from threadpoolctl import threadpool_info

    libc = "-".join(_platform.libc_ver()) or "libc-unknown"
    blas = sorted({f"{d['internal_api']}:{d.get('architecture')}" for d in threadpool_info()})
    targets = {t["current"] for f in opt_func_info().values() for t in f.values()}
    simd = ",".join(sorted(targets))
    return " ".join([_platform.machine(), libc, *blas, f"numpy:{simd}"])


def record(outcome: str) -> None:
    """Write :func:`platform` beside a study outcome just written (``<outcome>.platform``)."""
    from sims.files import write_text

    write_text(outcome + SUFFIX, platform() + "\n")


def recorded(outcome: str) -> str | None:
    """The platform an outcome was made on, or None where none was recorded."""
    try:
        with open(outcome + SUFFIX, encoding="utf-8") as f:
            return f.read().strip() or None
    except FileNotFoundError:
        return None

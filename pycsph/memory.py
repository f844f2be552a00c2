"""How much memory a new simulation may take: the estimate of the library against what the
operating system reports, checked before anything is allocated (a scene too large for the machine
was killed by the OS half-way through)."""

import os

try:
    import resource
except ImportError:  # not on Windows: no address-space limit to read
    resource = None

__all__ = ["available", "check_fits"]

_GIB = 2.0**30


def _meminfo_available():
    """MemAvailable of /proc/meminfo (bytes), or None off Linux."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        return None
    return None


def _address_space_left():
    """What the soft address-space limit (ulimit -v, RLIMIT_AS) leaves of this process's virtual
    size (bytes), or None if there is no limit or no /proc."""
    if resource is None:
        return None
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft == resource.RLIM_INFINITY:
        return None
    try:
        with open("/proc/self/statm") as f:
            size = int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except OSError:
        return None
    return max(0, soft - size)


def available():
    """(bytes, what) of the tighter of the memory the OS reports available and the address space
    the process limit leaves; (None, None) if neither is known."""
    found = [(b, what) for b, what in ((_meminfo_available(), "available memory (MemAvailable)"),
                                       (_address_space_left(), "address space left under the process limit"))
             if b is not None]
    return min(found) if found else (None, None)


def check_fits(need, n, subject="the simulation"):
    """MemoryError if need bytes (for n particles of subject) exceed what is available, saying both."""
    have, what = available()
    if have is not None and need > have:
        raise MemoryError(f"{subject} of {n} particles needs about {need / _GIB:.2f} GiB "
                          f"({need / n:.0f} bytes per particle) but only {have / _GIB:.2f} GiB is free "
                          f"({what}); use fewer particles or a machine with more memory")

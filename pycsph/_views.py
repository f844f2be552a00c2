"""Read-only field views whose write errors name the field (Simulation.field, _core.Simulation.field)."""

import numpy as np


class ReadOnlyField(np.ndarray):
    """A read-only numpy view of a libcsph field. Writing to it raises ValueError naming the field
    and the fields that are writable; computing with it gives plain arrays."""

    def __array_finalize__(self, obj):
        self.field_name = getattr(obj, "field_name", None)

    def _refuse(self):
        return ValueError(f"field {self.field_name!r} is read-only after init (derived or identity data): "
                          "write x, v, m, e, mat, S (and h with h_mode 'constant'), which the next run checks "
                          "and takes")

    def __setitem__(self, key, value):
        if not self.flags.writeable:
            raise self._refuse()
        super().__setitem__(key, value)

    def __array_ufunc__(self, ufunc, method, *inputs, out=None, **kwargs):
        if out is not None:
            for o in out:
                if isinstance(o, ReadOnlyField) and not o.flags.writeable:
                    raise o._refuse()
            kwargs["out"] = tuple(o.view(np.ndarray) if isinstance(o, ReadOnlyField) else o for o in out)
        inputs = tuple(x.view(np.ndarray) if isinstance(x, ReadOnlyField) else x for x in inputs)
        return getattr(ufunc, method)(*inputs, **kwargs)

"""XDMF 3 index of a snapshot series: a time-dependent point cloud for ParaView and VisIt.

The index is a Temporal Collection with one Uniform grid per snapshot: a
Polyvertex topology (one vertex per particle, connectivity ``/topology``),
the positions as geometry (``/fields/x``; in 1D the padded ``(n, 2)``
dataset ``/geometry``) and every field of the snapshot as a node-centred
attribute; in r-z also the scalars ``r``, ``z``, ``u_r``, ``u_z`` of the
snapshot's ``/rz`` group (the geometry is XY with x = r, y = z: the
meridional half-plane r >= 0). The heavy data stay in the HDF5 snapshot files, referenced by
paths relative to the index, so a run directory can be moved as a whole.
"""

import xml.etree.ElementTree as ET

from ._files import atomic_file

__all__ = ["grid_entry", "write_index"]

_NUMBER_TYPES = {"f": "Float", "i": "Int", "u": "UInt"}


def _attribute_type(shape, ncomp):
    if shape == "scalar" or ncomp == 1:
        return "Scalar"
    if shape == "vector":
        return "Vector"
    return "Matrix"


def grid_entry(f, name):
    """Description of one open snapshot file (an ``h5py.File``) for the index.

    Parameters
    ----------
    f : h5py.File
        The snapshot, open for reading.
    name : str
        Its file name relative to the index.
    """
    fields = []
    for key, ds in f["fields"].items():
        fields.append(dict(name=key, dims=list(ds.shape), dtype=ds.dtype.kind,
                           size=ds.dtype.itemsize, shape=_str(ds.attrs.get("shape", "scalar"))))
    dim = int(f.attrs["dim"])
    geometry = "/geometry" if dim == 1 else "/fields/x"
    for key, ds in (f["rz"].items() if "rz" in f else ()):
        fields.append(dict(name=key, path=f"/rz/{key}", dims=list(ds.shape), dtype=ds.dtype.kind,
                           size=ds.dtype.itemsize, shape="scalar"))
    topo = f["topology"]
    return dict(file=name, t=float(f.attrs["t"]), step=int(f.attrs["step"]), n=int(f.attrs["n"]),
                dim=dim, geometry=geometry, geometry_type="XYZ" if dim == 3 else "XY",
                topology=dict(dtype=topo.dtype.kind, size=topo.dtype.itemsize), fields=fields)


def _str(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def _data_item(parent, file, path, dims, kind, size):
    item = ET.SubElement(parent, "DataItem", Dimensions=" ".join(str(d) for d in dims),
                         NumberType=_NUMBER_TYPES[kind], Precision=str(size), Format="HDF")
    item.text = f"{file}:{path}"
    return item


def _grid(collection, entry):
    n = entry["n"]
    grid = ET.SubElement(collection, "Grid", Name=f"step_{entry['step']}", GridType="Uniform")
    ET.SubElement(grid, "Time", Value=repr(entry["t"]))
    topo = ET.SubElement(grid, "Topology", TopologyType="Polyvertex", NumberOfElements=str(n),
                         NodesPerElement="1")
    _data_item(topo, entry["file"], "/topology", [n], entry["topology"]["dtype"],
               entry["topology"]["size"])
    geom = ET.SubElement(grid, "Geometry", GeometryType=entry["geometry_type"])
    width = 3 if entry["dim"] == 3 else 2
    _data_item(geom, entry["file"], entry["geometry"], [n, width], "f", 8)
    for field in entry["fields"]:
        dims = field["dims"]
        ncomp = 1 if len(dims) == 1 else dims[1]
        attr = ET.SubElement(grid, "Attribute", Name=field["name"],
                             AttributeType=_attribute_type(field["shape"], ncomp), Center="Node")
        _data_item(attr, entry["file"], field.get("path", f"/fields/{field['name']}"), dims,
                   field["dtype"], field["size"])


def write_index(path, entries, name="particles"):
    """Write (atomically) the XDMF index of snapshot entries sorted by time.

    Parameters
    ----------
    path : str or Path
        The ``.xdmf`` file; replaced as a whole, so a viewer reading it while
        a run is going never sees a half-written index.
    entries : list of dict
        :func:`grid_entry` of each snapshot, file names relative to path.
    name : str
        Name of the collection (shown by the viewers).
    """
    root = ET.Element("Xdmf", Version="3.0")
    domain = ET.SubElement(root, "Domain")
    collection = ET.SubElement(domain, "Grid", Name=name, GridType="Collection",
                               CollectionType="Temporal")
    for entry in sorted(entries, key=lambda e: (e["t"], e["step"])):
        _grid(collection, entry)
    ET.indent(root)
    text = '<?xml version="1.0" ?>\n' + ET.tostring(root, encoding="unicode") + "\n"
    with atomic_file(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return path

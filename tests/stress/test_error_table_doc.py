"""docs/robustness.md's bad-input table says what the code raises: every row that the library or
pycsph's checks produce (particle data, written fields, parameters) is regenerated here and must
appear in the document verbatim. The file rows are left out: their messages quote HDF5's own
text and file sizes, which change with the h5py release."""

import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import error_table  # noqa: E402

DOC = (HERE.parents[1] / "docs" / "robustness.md").read_text()


def test_every_checked_row_of_the_table_is_current():
    cases = error_table.particle_cases() + error_table.written_cases() + error_table.parameter_cases()
    stale = []
    for label, make in cases:
        kind, text = error_table.message(make)
        row = f"| {error_table.escape(label)} | {kind} | `{error_table.escape(text)}` |"
        if row not in DOC:
            stale.append(row)
    assert not stale, ("docs/robustness.md is stale; regenerate with python tests/stress/error_table.py:\n"
                       + "\n".join(stale))

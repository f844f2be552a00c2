"""Each row of the verification table of README.md names the command that reproduces it: the
command runs, at a coarser resolution where the row's outcome holds there too, and gives the
row's verdict (a target met, the rings bounce, the bars part), not its exact numbers. A row
whose command has no verdict here fails, so a new row comes with its check.
"""

import pathlib
import re

import pytest

from pycsph import cli

# every row runs a case: the sanitizer CI leaves them to the release build
pytestmark = pytest.mark.slow

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def table_rows():
    """The `pycsph run` commands in the last column (command) of each row of the README's
    verification table."""
    text = README.read_text().split("## Verification", 1)[1]
    rows = [line for line in text.splitlines() if line.startswith("| ") and "`" in line]
    return [tuple(re.findall(r"`(pycsph run [^`]*)`", row.split("|")[-2])) for row in rows]


def run(command, out, capsys, coarse=()):
    """The report (stdout) of a `pycsph run` command, one thread, its plot written to out
    (in this process: test_cli.py runs the command line as a subprocess)."""
    args = command.split()[1:] + list(coarse) + ["--quiet", "--threads", "1", "--out", str(out)]
    code = cli.main(args)
    done = capsys.readouterr()
    assert code == 0, f"{command}: {done.err}"
    return done.out


def number(out, pattern):
    """The number (a percentage as a fraction) that the group of pattern matches in a
    report, lines matched one by one."""
    match = re.search(pattern, out, re.M)
    if match is None:
        raise ValueError(f"no {pattern!r} in\n{out}")
    text = match.group(1)
    return float(text.rstrip("%")) / 100.0 if text.endswith("%") else float(text)


L1_RHO = r"L1 error \(volume-weighted\): rho (\S+)"
TORO_END = {1: 0.25, 2: 0.15, 3: 0.012, 4: 0.035, 5: 0.035}  # Toro's table 4.1


def toro_reaches_its_end_time(*outs):
    return all(number(out, r", t = (\S+)$") == TORO_END[int(number(out, r"^Toro test (\d)"))]
               for out in outs)


def copper_targets(out):
    # plateau within 1 %, precursor within 10 %, both fronts within 2 %
    return (abs(number(out, r"^plateau sigma_xx .*error (\S+)\)")) <= 0.01
            and abs(number(out, r"^precursor sigma_xx .*error (\S+)\)")) <= 0.10
            and abs(number(out, r"precursor (\S+), plastic")) <= 0.02
            and abs(number(out, r", plastic (\S+)$")) <= 0.02)


def copper_l1(out):
    return number(out, r"sigma_xx/\|plateau\| (\S+),")


def bars_part(out):
    # both bars reversed, and their ends more than the initial spacing apart
    return (number(out, r"rebound velocity (\S+) of") > 0
            and number(out, r"gap at the end (\S+) spacings") > 1.0)


def piston_targets(out):
    # shock speed and the state behind it within 1 %, the energy balance with the work to 1e-10
    errors = re.search(r"error (\S+)\); behind it .*\(errors (\S+), (\S+), (\S+)\)", out)
    return (errors is not None and all(abs(float(e)) <= 0.01 for e in errors.groups())
            and abs(number(out, r"energy balance closes to (\S+)$")) <= 1e-10)


def channel_errors(out):
    """The max |u - u_exact| / u_peak of a couette_2d report at each sample time."""
    return [float(e) / 100.0 for e in re.findall(r"t = \S+: (\S+)%", out)]


def channel_viscosity(out):
    """The effective viscosity over eta of a couette_2d Poiseuille report (profile curvature)."""
    return number(out, r"curvature (\S+) eta")


def pipe_errors(out):
    """The max |u - u_exact| / u_peak of a poiseuille_pipe_rz report at each sample time."""
    line = next(line for line in out.splitlines() if line.endswith("(max |u - u_exact| / u_peak)"))
    return channel_errors(line)


# row commands -> (options of a coarse run, verdict on the reports of the commands)
VERDICTS = {
    ("pycsph run sod_1d --scheme csph --cfl 0.7",):
        ((), lambda out: number(out, L1_RHO) <= 1e-2),
    ("pycsph run sod_1d",):
        ((), lambda out: number(out, L1_RHO) <= 4e-3),
    ("pycsph run sod_1d --scheme tkc-muscl-shock --k-h 1.3",):
        ((), lambda out: max(number(out, r"oscillation rho/jump (\S+)"),
                             number(out, r"oscillation p/jump (\S+)")) <= 0.02),
    ("pycsph run noh_1d --scheme tkc-muscl-strong",):
        ((), lambda out: abs(number(out, r"plateau rho \S+ \((\S+) of")) <= 0.02
         and abs(number(out, r"shock at \S+ \((\S+) of its path\)")) <= 0.01
         and number(out, r"inversions (\d+),") == 0),
    tuple(f"pycsph run toro_1d --test {k}" for k in TORO_END):
        (("--n", "100"), toro_reaches_its_end_time),
    ("pycsph run sod_cylindrical_2d",):
        (("--n", "25"), lambda out: abs(number(out, r"relative difference (\S+)\)")) <= 0.02),
    ("pycsph run sod_spherical_rz",):
        ((), lambda out: abs(number(out, r"relative difference (\S+)\)")) <= 0.01),
    ("pycsph run lame_rz",):
        ((), lambda out: number(out, r"sigma_rr interior, exact P (\S+),") <= 0.02
         and number(out, r"sigma_tt interior, exact P (\S+),") <= 0.035),  # 0.028 measured at n = 20
    ("pycsph run copper_impact_1d",):
        ((), copper_targets),
    ("pycsph run copper_impact_1d --scheme csph --n 400", "pycsph run copper_impact_1d --n 400",
     "pycsph run copper_impact_1d --n 800"):
        ((), lambda csph, tkc, finer: copper_l1(tkc) < copper_l1(csph)
         and copper_l1(finer) < copper_l1(tkc)),
    ("pycsph run elastic_wave",):
        ((), lambda out: abs(number(out, r"speed .* error (\S+)")) <= 0.01
         and abs(number(out, r"wave energy change (\S+),")) <= 0.01),
    # the row says "not met": when a fix meets the targets, the row and this verdict change
    ("pycsph run beam_2d",):
        ((), lambda out: number(out, r"error (\S+)$") > 0.03 or number(out, r"lost per period (\S+);") > 0.02),
    ("pycsph run rings_2d --scheme tkc-muscl --limiter vanleer --artificial-stress 1", "pycsph run rings_2d"):
        ((), lambda *runs: all("bounced (both apart faster than 0.1): True" in out
                               and "pieces per ring 1 and 1" in out for out in runs)),
    ("pycsph run bar_rebound_1d --scheme csph", "pycsph run bar_rebound_1d",
     "pycsph run bar_rebound_1d --interfaces bonded"):
        ((), lambda csph, tkc, bonded: bars_part(csph) and bars_part(tkc)
         and not bars_part(bonded)),
    ("pycsph run bar_rebound_1d --n 100 --wall rigid",
     "pycsph run bar_rebound_1d --n 100 --wall anvil",
     "pycsph run bar_rebound_1d --n 100 --wall symmetry"):
        ((), lambda rigid, anvil, symmetry: bars_part(rigid) and bars_part(anvil)
         and not bars_part(symmetry)),
    ("pycsph run piston_1d", "pycsph run piston_1d --dim 2 --n 200"):
        ((), lambda one, two: piston_targets(one) and piston_targets(two)),
    # the wall treatment at ratio 0.1 (0.36 % at n = 20); ratio 1 with the control (within 2 %;
    # 0.62 % with the control's first version) and without it (4.7 %: the fluid-plate pairs'
    # first-order dissipation); first order flows as with eta + eta_num, here 2 eta (METHOD 6.2)
    ("pycsph run couette_2d --scheme tkc-muscl", "pycsph run couette_2d --scheme tkc-muscl --ratio 1 --control on",
     "pycsph run couette_2d --scheme tkc-muscl --ratio 1", "pycsph run couette_2d --flow poiseuille --ratio 1"):
        (("--n", "20"), lambda walls, control, off, first: max(channel_errors(walls)) <= 0.02
         and max(channel_errors(control)) <= 0.02 and max(channel_errors(off)) > 0.02
         and abs(channel_viscosity(first) / 2.0 - 1.0) <= 0.02),
    # the README row's numbers at n = 20 are 0.48 % and 0.23 % at most: 2 % is issue 19's target
    ("pycsph run poiseuille_pipe_rz", "pycsph run poiseuille_pipe_rz --ratio 1 --control on"):
        ((), lambda plain, control: len(pipe_errors(plain)) == len(pipe_errors(control)) == 4
         and max(pipe_errors(plain) + pipe_errors(control)) <= 0.02),
}


def test_every_row_names_a_command_with_a_verdict():
    rows = table_rows()
    assert len(rows) >= 10
    commanded = [row for row in rows if row]
    # the conservation row names the pytest files that hold it (they run in this suite)
    assert len(commanded) == len(rows) - 1
    assert sorted(commanded) == sorted(VERDICTS)


@pytest.mark.parametrize("row", sorted(VERDICTS), ids=lambda row: row[0][len("pycsph run "):])
def test_row_command_gives_its_verdict(row, tmp_path, capsys):
    coarse, verdict = VERDICTS[row]
    outs = [run(command, tmp_path / "plot.png", capsys, coarse) for command in row]
    assert verdict(*outs), "\n".join(outs)

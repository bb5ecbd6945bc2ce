"""The Python examples run headless and write their figure."""

import runpy
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "python"


def test_deformation_curves_draws_three_laws(tmp_path):
    out = tmp_path / "curves.png"
    done = subprocess.run([sys.executable, str(EXAMPLES / "deformation_curves.py"), str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000
    lines = done.stdout.splitlines()
    assert sum("Ω_c" in line for line in lines) == 2, done.stdout  # neo-Hookean, Mooney
    assert any(line.startswith("Skalak") and "no fold" in line for line in lines), done.stdout
    # Importing the script runs nothing (main() only as a program).
    assert "main" in runpy.run_path(str(EXAMPLES / "deformation_curves.py"), run_name="x")

"""A new weight function is one entry: added to a copy of spamcore/core/kernels.py alone, it is
accepted by the config, summed over the lattices, drawn in Fig. 1, and its registry entry's
Einstein integral and continuity hold (numba compiles the copy afresh)."""

import shutil
import subprocess
import sys

from conftest import ROOT

QUARTIC = '''

@njit(cache=True)
def quartic(r, h):
    """w = 15/(πh²)(1−q)⁴ and its first three r-derivatives (a test's kernel)."""
    q = r / h
    if q >= 1.0:
        return 0.0, 0.0, 0.0, 0.0
    p = 1.0 - q
    c = 1.0 / (np.pi * h * h)
    return (15.0 * c * p**4, -60.0 * c / h * p**3, 180.0 * c / h**2 * p**2,
            -360.0 * c / h**3 * p)

'''
ENTRY = '''    Kernel("quartic", quartic, einstein_integral=450.0 / 7.0, continuity=3,
           label="a quartic", colour="tab:green", linestyle="--"),
'''
CHECK = r'''
import copy, sys
import numpy as np
from scipy.integrate import quad
sys.path.insert(1, sys.argv[2] + "/tests")
from conftest import TINY_CONFIG
from spamcore import config
from spamcore.core import kernels
from spamcore.report.plots import lattice_sums as plots
from spamcore.theory import lattice_sums

assert kernels.__file__.startswith(sys.argv[1]), kernels.__file__
assert list(kernels.KERNELS)[-1] == "quartic" and len(kernels.KERNELS) == 7
raw = copy.deepcopy(TINY_CONFIG)
raw["lattice_sums"]["kernels"] = ["lucy", "quartic"]
raw["scenes"]["fig4"]["kernel"] = "quartic"
study = config.study(raw, config.read_yaml(sys.argv[2] + "/config/schema.yaml"))
assert study.scenes["fig4"].kernel == "quartic"
ds = lattice_sums.sweep(study.lattice_sums.kernels, ["square", "hexagonal"], [2.5, 3.0])
assert list(ds.kernel.values) == ["lucy", "quartic"] and bool((ds.density > 0.9).all())
plots.fig1_density({"lattice_sums": ds})
norm = quad(lambda r: 2 * np.pi * r * kernels.weight("quartic", r, 3.0), 0, 3.0)[0]
assert abs(norm - 1) < 1e-12, norm
kappa = lattice_sums.einstein_constant_quadrature("quartic", 3.0)
assert abs(kernels.integrated_einstein_constant("quartic", 3.0) / kappa - 1) < 1e-12
print("ok")
'''


def test_a_new_weight_function_is_one_entry_of_kernels_py(tmp_path):
    package = tmp_path / "spamcore"
    shutil.copytree(ROOT / "spamcore", package, ignore=shutil.ignore_patterns("__pycache__"))
    path = package / "core/kernels.py"
    text = path.read_text()
    text = text.replace("\n\n@dataclass(frozen=True)\nclass Kernel", QUARTIC
                        + "@dataclass(frozen=True)\nclass Kernel")
    text = text.replace("positive_definite=True),\n)", "positive_definite=True),\n" + ENTRY + ")")
    assert "quartic, einstein_integral" in text and "def quartic" in text
    path.write_text(text)
    env = {"SPAMCORE_NUMBA_CACHE": str(tmp_path / "numba"), "PATH": "/usr/bin:/bin"}
    result = subprocess.run([sys.executable, "-c", CHECK, str(package), str(ROOT)],
                            cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert result.stdout.strip().endswith("ok"), result.stderr[-3000:]

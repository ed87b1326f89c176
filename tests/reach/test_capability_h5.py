"""The reach map's HDF5 layout (docs/formats.md, "Reach maps") read back by h5py, as a user would:
the attributes, the two position datasets against positions.csv, S against the capability map
(S is the mean over the K equal-volume orientation cells of N), and a foreign HDF5 file refused by
`wsd reach --map`.

usage: test_capability_h5.py WSD_BINARY SCRATCH_DIR"""
import csv
import pathlib
import shutil
import subprocess
import sys

import h5py
import numpy as np


def main():
    wsd, scratch = sys.argv[1], pathlib.Path(sys.argv[2])
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    out = scratch / "ur10e"
    subprocess.run([wsd, "reach", "--robot", "ur10e", "--cell", "0.2", "--samples", "2e6", "--orientation-cells",
                    "576", "--out", str(out)], check=True, capture_output=True)
    with h5py.File(out / "capability.h5", "r") as f:
        assert f.attrs["format"] == "wsd-reach-map" and f.attrs["format_version"] == 1, dict(f.attrs)
        assert f.attrs["weight"] == "manipulability" and f.attrs["robot"] == "ur10e"
        shape = tuple(int(n) for n in f.attrs["shape"])
        assert f.attrs["task_dim"] == 3 and abs(f.attrs["cell"] - 0.2) < 1e-15
        assert abs(f.attrs["rotation_group_volume"] - 8 * np.pi ** 2) < 1e-12
        assert abs(f.attrs["joint_box_volume"] - (2 * np.pi) ** 6) < 1e-9
        s, s_err, coverage, hits = (f["positions"][name][...] for name in ("S", "S_stderr", "R_bins", "hits"))
        counts = f["capability/weighted_count"][...]
        capability = f["capability"].attrs
        assert capability["orientation_grid"] == "hopf-healpix-zyz" and capability["orientation_cells"] == 576
        assert capability["healpix_nside"] == 2
        assert s.shape == shape and counts.shape == shape + (576,), (s.shape, counts.shape)
        n = counts * capability["solution_count_scale"]
        assert np.allclose(n.mean(axis=3), s, rtol=1e-9, atol=1e-12), np.abs(n.mean(axis=3) - s).max()
        assert np.allclose(coverage, (counts > 0).mean(axis=3))
        lower, cell = f.attrs["lower"], f.attrs["cell"]
    with open(out / "positions.csv") as rows:
        reader = csv.DictReader(rows)
        assert reader.fieldnames == ["x", "y", "z", "S", "S_stderr", "R_bins", "samples"], reader.fieldnames
        listed = 0
        for row in reader:
            index = tuple(int(np.floor((float(row[a]) - lower[i]) / cell)) for i, a in enumerate("xyz"))
            assert int(row["samples"]) == hits[index] > 0
            assert float(row["S"]) == s[index] and float(row["S_stderr"]) == s_err[index]
            listed += 1
        assert listed == int((hits > 0).sum()), (listed, int((hits > 0).sum()))
    # An HDF5 file that is not a reach map: one line, exit 2.
    foreign = scratch / "foreign.h5"
    with h5py.File(foreign, "w") as f:
        f.attrs["format"] = "something-else"
        f["data"] = np.zeros(3)
    result = subprocess.run([wsd, "reach", "--map", str(foreign), "--position", "0,0,0"], capture_output=True, text=True)
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and "not a wsd reach map" in result.stderr, result
    shutil.rmtree(scratch)
    print("reach map HDF5 layout: ok")


if __name__ == "__main__":
    main()

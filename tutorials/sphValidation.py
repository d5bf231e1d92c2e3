"""Shared pieces of the validation tutorials' validate.py scripts (/usr/bin/python3 with numpy,
matplotlib and VTK's Python module, Debian's python3-numpy, python3-matplotlib and python3-vtk9).

The particles are read from the VTK files scourSphFoam writes beside the time directories
(VTK/<cloud>.vtp.series and VTK/<cloud>_<index>.vtp, writeVTK yes in system/sphDict): positions
in case coordinates, U, the engine's type code (low byte 0: fluid) and the other fields."""

import json
import math
import os

import numpy as np


def shared_data_file(name):
    """A file of the project's validation data (../shared/data/validation beside the project, or
    $SCOUR_SHARED_DIR/data/validation)."""
    here = os.path.dirname(os.path.realpath(__file__))
    candidates = []
    if os.environ.get("SCOUR_SHARED_DIR"):
        candidates.append(os.environ["SCOUR_SHARED_DIR"])
    if os.environ.get("SCOUR_PROJECT_DIR"):
        candidates.append(os.path.join(os.environ["SCOUR_PROJECT_DIR"], "..", "shared"))
    candidates.append(os.path.join(here, "..", "..", "shared"))
    for c in candidates:
        f = os.path.join(c, "data", "validation", name)
        if os.path.isfile(f):
            return f
    raise FileNotFoundError("validation data file %s not found (set SCOUR_SHARED_DIR)" % name)


def read_csv(path):
    """A validation CSV: '#' comment lines, one header line, numeric rows -> dict of columns."""
    with open(path) as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    header = lines[0].split(",")
    rows = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    return {h: rows[:, k] for k, h in enumerate(header)}


def read_series(case=".", cloud="sph"):
    """[(time, path)] of the case's VTK/<cloud>.vtp.series."""
    series = os.path.join(case, "VTK", cloud + ".vtp.series")
    with open(series) as f:
        files = json.load(f)["files"]
    return [(float(e["time"]), os.path.join(case, "VTK", e["name"])) for e in files]


def read_cloud(path):
    """The particles of one .vtp file: dict of numpy arrays (x: positions, and every point
    array: U, rho, p, mass, type, phase, ...)."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy

    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    out = {"x": vtk_to_numpy(pd.GetPoints().GetData()).astype(float)}
    arrays = pd.GetPointData()
    for k in range(arrays.GetNumberOfArrays()):
        out[arrays.GetArrayName(k)] = vtk_to_numpy(arrays.GetArray(k))
    return out


def at_time(series, t, tol=1e-9):
    """The path of the written time nearest to t (within tol relative to t)."""
    best = min(series, key=lambda e: abs(e[0] - t))
    if abs(best[0] - t) > tol * max(abs(t), 1e-30):
        raise ValueError("time %g not written (nearest %g)" % (t, best[0]))
    return best[1]


def fluid(cloud):
    """Mask of the fluid particles (type code low byte 0, src/sph/core/ParticleType.H)."""
    return (cloud["type"].astype(np.int64) & 0xFF) == 0


def lattice_spacing(cloud, axis=1):
    """dp from the initial lattice: the smallest spacing of the fluid rows along axis."""
    y = np.unique(np.round(cloud["x"][fluid(cloud), axis], 12))
    return float(np.min(np.diff(y)))


def row_means(cloud, dp, axis=1, field="U", component=0, origin=0.0):
    """Mean position along axis and mean field component of every row of fluid particles (rows
    of the initial lattice, at origin + (k + 1/2) dp)."""
    m = fluid(cloud)
    y = cloud["x"][m, axis]
    v = cloud[field][m] if cloud[field].ndim == 1 else cloud[field][m, component]
    k = np.rint((y - origin) / dp - 0.5).astype(int)
    rows = np.unique(k)
    ym = np.array([y[k == r].mean() for r in rows])
    vm = np.array([v[k == r].mean() for r in rows])
    return ym, vm


def quadratic_at(z, u, y):
    """The quadratic through the three rows nearest y (the rows' mean heights z, sorted),
    evaluated at y: the SPH profile at the heights of an analytical table, as the engine tests
    do (tests/sph/testSphPhysics.C channelProfileError)."""
    k = int(np.searchsorted(z, y))
    k = min(max(k, 1), len(z) - 2)
    a, b, c = k - 1, k, k + 1
    la = (y - z[b]) * (y - z[c]) / ((z[a] - z[b]) * (z[a] - z[c]))
    lb = (y - z[a]) * (y - z[c]) / ((z[b] - z[a]) * (z[b] - z[c]))
    lc = (y - z[a]) * (y - z[b]) / ((z[c] - z[a]) * (z[c] - z[b]))
    return la * u[a] + lb * u[b] + lc * u[c]


def poiseuille_startup(y, t, L, nu, F, terms=400):
    """Start-up plane Poiseuille flow between fixed plates y = 0 and L driven by F from rest
    (Morris et al. 1997; analytic_formulas.md)."""
    u = F / (2 * nu) * y * (L - y)
    for n in range(terms):
        k = 2 * n + 1
        u -= (4 * F * L**2 / (nu * math.pi**3 * k**3) * np.sin(math.pi * y * k / L)
              * math.exp(-(k**2) * math.pi**2 * nu * t / L**2))
    return u


def couette_startup(y, t, L, nu, V0, terms=2000):
    """Start-up Couette flow, plate y = 0 fixed, plate y = L moving at V0 from t = 0 (Morris et
    al. 1997; analytic_formulas.md)."""
    u = V0 * y / L
    for n in range(1, terms + 1):
        u += (2 * V0 / (n * math.pi) * (-1) ** n * np.sin(n * math.pi * y / L)
              * math.exp(-nu * n**2 * math.pi**2 * t / L**2))
    return u


def write_table(path, header, rows):
    """A whitespace-separated table with a '#' header line (gnuplot, numpy.loadtxt)."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as f:
        f.write("# " + "  ".join(header) + "\n")
        for r in rows:
            f.write("  ".join("%.6g" % v if isinstance(v, float) else str(v) for v in r) + "\n")


def pyplot():
    """matplotlib's pyplot on the file-only Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def startup_channel_report(case, title, table_name, exact, L, scale, scale_name,
                           times=(0.0225, 0.045, 0.1125, 0.225)):
    """The start-up channel flows of Morris et al. (1997) (poiseuille, couette): the mean x
    velocity of each row of fluid particles, taken at the table's heights by the quadratic
    through the three nearest rows, against the tabulated series at each table time over the
    interior points 0 < y < L (the wall values are boundary conditions):
        L2  = sqrt(sum (u - u_exact)^2 / sum u_exact^2),   max = max |u - u_exact| / max u_exact;
    then the centre-line velocity of the sphProbes function (postProcessing/centreLine/0/U)
    against exact(L/2, t), relative to "scale" (printed as "scale_name").  exact(y, t) is the
    series solution.  Writes validation/profileErrors.dat, validation/profiles.png and
    validation/centreLine.png."""
    table = read_csv(shared_data_file(table_name))
    series = read_series()
    dp = lattice_spacing(read_cloud(at_time(series, 0.0)))
    y = table["y_m"]
    interior = (y > 0) & (y < L)
    rows, profiles = [], []
    print("%s: %d particles across (dp = %g m)" % (case, round(L / dp), dp))
    print("%10s %10s %10s" % ("t [s]", "L2 [%]", "max [%]"))
    for t in times:
        cloud = read_cloud(at_time(series, t))
        z, u = row_means(cloud, dp)
        ex = table["u_t%gs" % t]
        usph = np.array([quadratic_at(z, u, yy) for yy in y[interior]])
        e = usph - ex[interior]
        l2 = float(np.sqrt(np.sum(e**2) / np.sum(ex[interior] ** 2)))
        emax = float(np.max(np.abs(e)) / np.max(ex))
        rows.append((t, l2, emax))
        profiles.append((t, z, u))
        print("%10g %10.3f %10.3f" % (t, 100 * l2, 100 * emax))
    write_table("validation/profileErrors.dat", ["t[s]", "L2_relative", "max_relative"], rows)

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 4))
    fine = np.linspace(0, L, 201)
    for k, (t, z, u) in enumerate(profiles):
        c = "C%d" % k
        ax.plot(exact(fine, t) * 1e6, fine * 1e3, "-", color=c, label="series, t = %g s" % t)
        ax.plot(u * 1e6, z * 1e3, "o", color=c, ms=3, mfc="none")
    ax.set_xlabel("u [um/s]")
    ax.set_ylabel("y [mm]")
    ax.set_title("%s start-up: SPH rows (o), %d across" % (title, round(L / dp)))
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("validation/profiles.png", dpi=80)

    probe = "postProcessing/centreLine/0/U"
    if os.path.isfile(probe):
        tc, uc = [], []
        for line in open(probe):
            if line.startswith("#"):
                continue
            w = line.replace("(", " ").replace(")", " ").split()
            tc.append(float(w[0]))
            uc.append(float(w[1]))
        tc, uc = np.array(tc), np.array(uc)
        ex = np.array([exact(np.array([L / 2]), t)[0] for t in tc])
        print("centre line: max |u - u_exact| / %s = %.3f %%"
              % (scale_name, 100 * np.max(np.abs(uc - ex)) / scale))
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(tc, ex * 1e6, "-k", label="series")
        ax.plot(tc[::4], uc[::4] * 1e6, "o", ms=3, mfc="none", label="SPH (sphProbes)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("u(L/2) [um/s]")
        ax.legend()
        fig.tight_layout()
        fig.savefig("validation/centreLine.png", dpi=80)
    print("wrote validation/profileErrors.dat, validation/profiles.png, validation/centreLine.png")

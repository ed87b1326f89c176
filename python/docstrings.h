// The help texts of the `wsd` Python module (help(wsd.plan), IDE tooltips): arguments with units,
// returns, errors and a short example each. docs/python.md is the overview; python/wsd.pyi the types.
#pragma once

namespace wsd::doc {

inline constexpr char kModule[] =
    R"(wsd: workspace density approximation and dexterity-aware planning of robot manipulators.

Robots are named as `wsd --robot` takes them (a preset such as "ur10e" or "planar-3", a robot YAML
or a URDF path) or given as a wsd.Robot. Arrays are numpy arrays of doubles, one point per row, in
the command line's units (metres, radians). Bad input raises ValueError with the command line's
one-line message, a failed write OSError; long calls release the GIL and stop on Ctrl-C.
See docs/python.md.)";

inline constexpr char kRobot[] = R"(A serial chain: its joints, limits and forward kinematics.

Made by wsd.robot(name); every function that takes a robot also takes the name itself.

Example:
    >>> ur10e = wsd.robot("ur10e")
    >>> ur10e.dof, ur10e.task_dim
    (6, 3))";

inline constexpr char kRobotPosition[] = R"(End-effector point at joint values q.

Args:
    q: dof joint values (radians; metres for prismatic joints).
Returns:
    task_dim coordinates [m] in the base frame (x, y, z; x, y for a planar chain).
Raises:
    ValueError: q does not hold one value per joint.
Example:
    >>> wsd.robot("planar-2").position([0.0, 0.0])
    array([0., 1.]))";

inline constexpr char kRobotFunction[] = R"(The robot named `name`, resolved as `wsd --robot NAME` resolves it.

Args:
    name: a preset (ur10e, planar-N for N = 1 ... 64; wsd.presets()), a robot YAML file or a
        URDF file (str or os.PathLike; docs/robots.md), or a wsd.Robot (returned as it is).
Returns:
    wsd.Robot.
Raises:
    ValueError: none of these, or a robot file with an error (the message names the file and key).
Example:
    >>> wsd.robot("planar-3").dof
    3)";

inline constexpr char kPresets[] = R"(The preset robot names (planar-N stands for N = 1 ... 64).

Example:
    >>> "ur10e" in wsd.presets()
    True)";

inline constexpr char kBackends[] =
    R"(The moment back-end names of wsd.moments (exact, monte-carlo, convolution, cut:K, ...).

Example:
    >>> "exact" in wsd.backends()
    True)";

inline constexpr char kMoments[] = R"(Raw workspace moments E[x^k], |k| <= order, of the end-effector point.

The same numbers as `wsd moments --robot ROBOT --order ORDER --backend BACKEND`.

Args:
    robot: a wsd.Robot, preset name, robot YAML or URDF path.
    order: the highest total degree |k| (>= 0).
    backend: a moment back end (wsd.backends()).
    **options: the back end's flags without dashes, `_` for `-`: samples, seed, sampler, weight
        (monte-carlo), cells, angular_nodes (convolution), ... (docs/command-line.md).
Returns:
    dict with `exponents` (M x r int array, one row k per moment), `values` (M, metres^|k|),
    `stderr` (M; 0 for deterministic back ends), `evaluations` (work count), `total_weight` and
    `total_weight_stderr` (E[w] of a weighted back end, else 1 and 0).
Raises:
    ValueError: an unknown back end or option, a value out of range, a cost over the limits.
Example:
    >>> m = wsd.moments("planar-2", 2)
    >>> dict(zip(map(tuple, m["exponents"]), m["values"]))[(2, 0)]
    0.25)";

inline constexpr char kSampleWorkspace[] = R"(End-effector points at joints drawn uniformly on their limits.

The monte-carlo back end's sampler, deterministic in seed.

Args:
    robot: a wsd.Robot, preset name, robot YAML or URDF path.
    n: the number of points (>= 1, within the memory limit).
    seed: a non-negative integer.
Returns:
    n x task_dim array of points [m].
Raises:
    ValueError: n or seed out of range.
Example:
    >>> wsd.sample_workspace("ur10e", 1000, seed=2).shape
    (1000, 3))";

inline constexpr char kFitDensity[] = R"(The workspace density of a robot, as `wsd density` fits it.

Args:
    robot: a wsd.Robot, preset name, robot YAML or URDF path.
    method: agm-hom, gaussian, batch, em (a Gaussian mixture) or maxent (a maximum-entropy density).
    **options: the keys of a config's `density` map: order, depth, fitter, beta (agm-hom), batches
        (batch), components, samples, seed (em), order, moments, samples, seed, solver, cells,
        weight (maxent); docs/formats.md.
Returns:
    wsd.Mixture or wsd.MaxEntDensity.
Raises:
    ValueError: an unknown method or option, or a value out of range.
Example:
    >>> density = wsd.fit_density("ur10e", method="maxent", order=4)
    >>> density.logpdf(np.array([[0.6, 0.2, 0.4]])).shape
    (1,))";

inline constexpr char kReadDensity[] = R"(A density file written by `wsd density --out`, validated.

Args:
    path: a mixture JSON or a max-entropy density file.
Returns:
    wsd.Mixture or wsd.MaxEntDensity.
Raises:
    ValueError: the file is missing or malformed (the message names the file and key).
Example:
    >>> density = wsd.read_density("ur10e.json"))";

inline constexpr char kReadMixture[] = R"(A mixture JSON file (`wsd density --out`), validated.

Args:
    path: the file.
Returns:
    wsd.Mixture.
Raises:
    ValueError: the file is missing or malformed (the message names the file and key).
Example:
    >>> mixture = wsd.read_mixture("ur10e.json"))";

inline constexpr char kMixture[] = R"(A Gaussian mixture in the robot's task space (base frame, metres).

Made by wsd.fit_density, wsd.read_mixture or wsd.Mixture.from_json; len() is its component count.

Example:
    >>> mixture = wsd.fit_density("ur10e", method="agm-hom", order=4, depth=1)
    >>> len(mixture), mixture.dim
    (6, 3))";

inline constexpr char kMaxEnt[] = R"(A maximum-entropy density on a support box of the task space.

log p(x) = sum_k c_k z^k - log_normalizer inside the box, -inf outside, z = transform (x - center)
(docs/formats.md, "Max-entropy density"). Made by wsd.fit_density(robot, method="maxent"),
wsd.read_density or wsd.MaxEntDensity.from_json.

Example:
    >>> density = wsd.fit_density("ur10e", method="maxent", order=4)
    >>> density.dim, density.order
    (3, 4))";

inline constexpr char kLogPdf[] = R"(Log density at each row of X, by the batched kernel on all cores; releases the GIL.

Args:
    X: N x dim points [m], any float dtype and memory layout.
Returns:
    N log densities [log 1/m^dim] (-inf outside a max-entropy support or beyond a double's reach).
Raises:
    ValueError: X is not N x dim.
Example:
    >>> density.logpdf(np.zeros((1, density.dim))).shape
    (1,))";

inline constexpr char kSample[] = R"(n independent draws of the density, deterministic in seed; releases the GIL.

Args:
    n: the number of draws (>= 1).
    seed: a non-negative integer.
Returns:
    n x dim array of points [m].
Raises:
    ValueError: n or seed out of range.
Example:
    >>> density.sample(100, seed=3).shape[0]
    100)";

inline constexpr char kToJson[] = R"(The density's file text (docs/formats.md), as `wsd density --out` writes it.

Example:
    >>> text = density.to_json())";

inline constexpr char kFromJson[] = R"(A density from its file text, validated.

Args:
    text: the file's text (to_json()).
Raises:
    ValueError: malformed text (the message names the key).
Example:
    >>> copy = type(density).from_json(density.to_json()))";

inline constexpr char kReachMap[] = R"(A solution-count and capability map without IK, as `wsd reach` builds it.

Args:
    robot: a wsd.Robot, preset name, robot YAML or URDF path.
    cell: the grid's cell edge [m].
    samples: joint configurations drawn.
    seed: a non-negative integer.
    sampler: "pseudo" or "sobol".
    orientation_cells: K, the cells of the orientation grid (0: positions only).
    weight: the pose weight (manipulability, or none).
Returns:
    dict of numpy arrays: S, S_stderr, R_bins, hits ([nx, ny, nz]), N ([nx, ny, nz, K], the solution
    count per pose cell), `lower` (the grid's lower corner [m]) and `cell` [m]. Cell (i, j, k)
    spans lower + [i, i + 1) * cell (docs/formats.md, "Reach maps").
Raises:
    ValueError: an option out of range or a map over the limits.
Example:
    >>> reach = wsd.reach_map("ur10e", cell=0.2, samples=10**5, orientation_cells=0)
    >>> reach["S"].ndim
    3)";

inline constexpr char kReachQuery[] =
    R"((N, reachable) at a pose, from a capability.h5 written by `wsd reach --out DIR`.

Args:
    path: the capability.h5 file.
    position: 3 values [m] (a planar map ignores z).
    rotation: 3 x 3 rotation matrix of the tool.
Returns:
    (N, reachable): the mean IK solution count there and whether it is positive.
Raises:
    ValueError: a missing or malformed file.
Example:
    >>> n, reachable = wsd.reach_query("DIR/capability.h5", np.array([0.6, 0.2, 0.4])))";

inline constexpr char kRun[] = R"(Runs an experiment or sweep file as `wsd run` does.

Args:
    config: the YAML file (docs/formats.md, "Runs and sweeps").
    out: the results folder (default results/<name>/<UTC stamp>); new or empty.
    resume: a results folder to continue instead.
    force: replace `out` when it holds wsd's results.
    retry_failed: with resume, redo the failed runs.
Returns:
    The exit code: 0 every run ok, 1 some run failed; read the folder with wsd.read_results.
Raises:
    ValueError: bad input (nothing is written); OSError: a failed write.
Example:
    >>> wsd.run("experiments/moment_accuracy/experiment.yaml", out="/tmp/moments")
    0)";

inline constexpr char kPlan[] = R"(Plans every run of a `kind: plan` config, as `wsd plan --config` does.

The runs go through the command line's own engine, so the records hold the numbers `wsd plan`
writes, bit for bit. Releases the GIL; Ctrl-C stops between the planner's iterations.

Args:
    config: a dict in the config dialect (docs/planning.md, "Config"), YAML text (a str with a line
        break or ": "), or the path of a YAML file (str or os.PathLike); one config, no `sweep:`
        (wsd.run runs sweeps).
    out: the results folder to write, as `wsd plan --out` (new or empty; rows.csv, meta.json,
        summary.json, the path, tree, costs and trajectory CSVs). None: a temporary folder,
        removed once read.
    force: replace `out` when it holds wsd's results.
Returns:
    A list of one dict per run (objectives x planners x seeds, in run order). Its keys are the
    rows.csv columns (run, run_key, objective, gamma, form, planner, seed, reached, J1, J2, cost,
    length_m, planning_time_s, ..., status, error) with their values (int, float or str; None where
    the field is empty), plus `joints` (N x dof array, radians: the path file's q columns) and
    `points` (N x 3 array, x, y, z [m]) of the path's nodes; both None for a run without a path
    file (failed, unsupported, `artifacts: false`).
Raises:
    ValueError: bad input, with the command line's message naming the key (an unknown key, a list
        where a number goes, an `out` that is a file or a symlink); nothing is written.
    OSError: a failed write. KeyboardInterrupt: Ctrl-C (an `out` folder stays, resumable).
Example:
    >>> runs = wsd.plan("experiments/pass_ur10e/experiment.yaml")
    >>> runs[0]["objective"], runs[0]["J1"], runs[0]["points"].shape)";

inline constexpr char kDexterityMap[] = R"(Dexterity measures on a grid of a UR arm's horizontal task plane.

The same values as the maps.csv of a `kind: dexterity-maps` experiment with these settings,
computed in memory by that kind's code. The task orientation and the IK branch are the start's.
Releases the GIL; Ctrl-C stops between rows.

Args:
    robot: a UR-family wsd.Robot, preset name or robot file.
    plane_z: the plane's height [m]; None: the start's flange height (it must be on the plane).
    step: the grid spacing [m].
    half_width: the grid spans [-half_width, half_width]^2 [m].
    orientations: the super-Fibonacci orientation set of R (>= 1).
    density: the `density` map of the config (dict), a method name, or None (agm-hom's defaults).
    start_joints_deg: the start configuration [deg] (default: the PASS start).
    joint_limits_deg: |theta_i| <= this for R and the branches [deg].
    measures: the measures to compute (default: density, reachability, manipulability,
        inverse_condition; docs/mathematics.md lists all).
Returns:
    dict with `x`, `y` (nx grid coordinates [m]), `plane_z`, and one ny x nx array per measure, row
    j at y[j], column i at x[i]: density (p / max p), reachability (R, 0 ... 1), manipulability (w),
    inverse_condition (1/kappa), branches (IK branches reaching the task pose), ...
Raises:
    ValueError: not a UR-family robot, a start off the plane, a value out of range (the message
        names the config key, e.g. grid.step).
Example:
    >>> maps = wsd.dexterity_map("ur10e", step=0.1, orientations=64)
    >>> maps["reachability"].shape == (len(maps["y"]), len(maps["x"]))
    True)";

inline constexpr char kReadResults[] =
    R"(The rows of a results folder (`wsd run`, `wsd plan`, wsd.plan(out=...)) as a table.

Args:
    folder: the results folder (str or os.PathLike), holding meta.json and rows.csv.
Returns:
    A pandas DataFrame when pandas imports, else a wsd.Columns (a dict of numpy arrays), one column
    per rows.csv column in its order: int64 where every field is an integer, float64 where every
    field is a number or empty (NaN), else str. Both carry `.attrs`: `meta` (meta.json as a dict)
    and `roles` ({column: "parameter", "result", "contract", "timing", "informational" or None},
    the column roles of tools/gate/roles.json; a roles.json in the folder comes first).
Raises:
    ValueError: not a wsd results folder, or a damaged rows.csv or meta.json (one line naming it).
Example:
    >>> rows = wsd.read_results("results/density_accuracy/reference")
    >>> len(rows), rows.attrs["roles"]["hellinger"]
    (252, 'result'))";

inline constexpr char kColumns[] = R"(The columns of a results folder without pandas: {name: numpy array}.

Returned by wsd.read_results when pandas is not installed; `attrs` holds `meta` and `roles` as a
DataFrame's attrs would.

Example:
    >>> rows = wsd.read_results("results/density_accuracy/reference")
    >>> rows["hellinger"].mean())";

}  // namespace wsd::doc

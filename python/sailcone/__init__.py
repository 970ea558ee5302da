"""sailcone: equilibria, stability and bifurcations of spinning solar sails in circular orbits.

A thin binding of the C++ library's façade (``#include <sailcone/sailcone.hpp>``), after
Lawrence & Whorton, "Solar Sail Dynamics and Coning Control in Circular Orbits" (J. Guidance,
Control, and Dynamics): torques (Eqs. 17-24), equilibria (25-31), stability (33-64) and
control (65-70). Units are SI and angles radians everywhere, except arguments whose names end
in ``_deg``.

Errors: bad input raises ValueError with the same one-line message as the command line (key
path, allowed range, value received); I/O failures raise OSError; an analysis that cannot
answer raises sailcone.AnalysisError. Long calls release the GIL and stop on Ctrl-C.
"""

import functools as _functools
import os as _os
import re as _re
import sys as _sys

from ._build import PYTHON as _BUILT_FOR, PYTHON_VERSION as _BUILT_VERSION

try:
    import numpy as _np

    from . import _sailcone
except ImportError as _e:  # another interpreter first on PATH (a pyenv shim), or numpy missing
    raise ImportError(
        f"sailcone was built for {_BUILT_FOR} (Python {_BUILT_VERSION}); this is {_sys.executable} "
        f"(Python {_sys.version.split()[0]}), and importing failed: {_e}. Run it with {_BUILT_FOR}, or install "
        f"what is missing for this interpreter (Debian: python3-numpy)") from None

from ._sailcone import (AnalysisError, Case, Equilibrium, EQUILIBRIUM_IDS, __version__,  # noqa: F401
                        paper_example)
from ._tables import EquilibriumTable, Table, csv_columns as _csv_columns, records_frame  # noqa: F401
from ._results import (BifurcationCurveResult, ContinuationResult, EquilibriumBranchesResult, MinDampingResult, MinGainResult, MonteCarloResult,  # noqa: F401
                       Linearization, Params, PeriodicResult, QuasiPeriodicResult, Result, RootLocus, SeasonResult, Simulation,
                       TorusContinuationResult, TradeSummary, VerificationResult)

__all__ = ["AnalysisError", "Bifurcation", "BifurcationCurveResult", "Case", "ContinuationResult", "Equilibrium",
           "EquilibriaResult", "EquilibriumBranchesResult",
           "EQUILIBRIUM_IDS",
           "EquilibriumTable", "Linearization", "MinDampingResult", "MinGainResult", "MonteCarloResult", "Params",
           "PeriodicResult", "QuasiPeriodicResult", "Result", "RootLocus", "SeasonResult", "Simulation", "Table", "TorusContinuationResult", "TradeSummary", "VerificationResult",
           "bifurcation", "continue_response", "equilibria", "equilibria_grid", "init", "linearize", "min_damping",
           "min_gain", "monte_carlo", "paper_example", "params", "periodic", "records_frame", "report",
           "root_locus", "robust_gain", "season", "simulate", "trade", "verify", "__version__"]


def _fields(**renames):
    """Messages name the library's fields; say the argument names of this module instead."""
    def wrap(f):
        @_functools.wraps(f)
        def inner(*args, **kwargs):
            try:
                return f(*args, **kwargs)
            except ValueError as e:
                text = str(e)
                for old, new in renames.items():
                    text = _re.sub(rf"^{_re.escape(old)}:", f"{new}:", text)
                    text = text.replace(f"`{old}`", f"`{new}`")
                if text == str(e):
                    raise
                raise ValueError(text) from None
        return inner
    return wrap


def equilibria_grid(case, spin_ratios, damping_gain=3e-3):
    """Every equilibrium at every spin of a grid, as numpy columns (vectorized in C++).

    Parameters
    ----------
    case : Case
    spin_ratios : array_like of float
        omega_no/omega_o [-], one-dimensional.
    damping_gain : float
        k_d of Eq. (66) [N m s/rad] for the numerical engine's verdicts (where the closed
        forms do not apply).

    Returns
    -------
    EquilibriumTable
        One row per equilibrium: ``spin_index``, ``spin_ratio``, ``type_code`` (``id`` and
        ``signed_id`` as string arrays), ``cos_beta_sign``, ``beta`` [rad], ``phi`` [rad],
        ``n_L`` (n x 3), ``margins`` (n x 2) [N m], ``stable`` (bool); ``method``. The rows
        at each spin are those of ``equilibria(case, spin)``, in the same order.
    """
    d = _sailcone._equilibria_grid(case, _np.ascontiguousarray(spin_ratios, dtype=_np.float64), damping_gain)
    method = d.pop("method")
    t = EquilibriumTable(d)
    t.method = method
    return t


class Bifurcation:
    """The bifurcation diagram of a case (Fig. 4).

    Attributes
    ----------
    method : str
        "closed_form" or "numerical" (the sun off the orbit normal).
    grid : numpy array
        The spins [-] of the sweep (0 added when inside the range).
    branches : list of dict
        Closed form: I.A, I.B and each type III branch that reaches into the range, with
        ``id``, ``signed_id``, ``cos_beta_sign`` and numpy ``spin_ratio``, ``beta`` [rad],
        ``cos_beta``, ``stable`` (``stable[i]`` holds from sample i to i + 1). The exact
        branch ends (Eqs. 31a-f) and type I thresholds (57, 58) are samples of their branches.
    type_i_thresholds : dict
        {"I.A": {"stable_above", "binding"}, "I.B": {"stable_below", "binding"}} [-].
    branch_ends : dict
        Per signed type III id: the end equation, the spin ratio where |cos beta| = 1, and
        the existence interval.
    type_ii_stable : dict
        Verdicts of II.A.1, II.A.2 and II.B at zero spin.
    table : EquilibriumTable or None
        Where the closed forms do not apply: the numerical engine's equilibria per grid spin.
    """

    def __init__(self, d):
        self.method = d["method"]
        self.reason = d["reason"]
        self.spin_ratio_min = d["spin_ratio_min"]
        self.spin_ratio_max = d["spin_ratio_max"]
        self.grid = d["grid"]
        self.branches = d["branches"]
        self.type_i_thresholds = d.get("type_i_thresholds")
        self.branch_ends = d.get("branch_ends")
        self.type_ii_stable = d.get("type_ii_stable")
        self.zero_spin_inside = d.get("zero_spin_inside", bool(self.grid[0] <= 0 <= self.grid[-1]))
        self.table = EquilibriumTable(d["table"]) if "table" in d else None
        self._text = d["text"]
        self._csv = d["csv"]

    def columns(self):
        """bifurcation.csv's columns as numpy arrays, under its names."""
        lines = self._csv.splitlines(keepends=True)
        return _csv_columns(lines[0], lines[1:])

    def to_frame(self):
        """bifurcation.csv (every equilibrium at every grid spin) as a pandas DataFrame, its
        columns exactly the file's."""
        from ._tables import _pandas
        return _pandas("to_frame()").DataFrame(self.columns())

    def to_dict(self):
        """The sailcone.bifurcation document, equal to the bifurcation.json the command writes
        (computed again from the same arguments: the sweep is cheap, the document large)."""
        import json as _json
        return _json.loads(_sailcone._bifurcation_json(*self._document_args))

    def branch(self, signed_id):
        """The branch with this signed id, e.g. "III.A.2+" or "I.A"."""
        for b in self.branches:
            if b["signed_id"] == signed_id:
                return b
        raise KeyError(signed_id)

    def plot(self, ax=None, y="cos_beta"):
        """Draw the diagram with matplotlib (when installed) on ``ax``; returns the axes."""
        from ._plot import plot_bifurcation
        return plot_bifurcation(self, ax, y)

    def __repr__(self):
        """What ``sailcone bifurcation`` prints (the branches, their ends and the thresholds)."""
        return self._text.rstrip("\n")


@_fields(spin_ratio_min="spin_min", spin_ratio_max="spin_max")
def bifurcation(case, spin_min=None, spin_max=None, points=2001, damping_gain=3e-3):
    """Every equilibrium over a grid of spins: the diagram of Fig. 4.

    Parameters
    ----------
    case : Case
    spin_min, spin_max : float, optional
        omega_no/omega_o [-]; default +-H, 1.25 times the largest branch end or threshold.
    points : int
        Grid points (0 is added when inside the range).
    damping_gain : float
        k_d [N m s/rad] for the numerical engine where the closed forms do not apply.

    Returns
    -------
    Bifurcation
        ``branches`` with numpy arrays, the type I thresholds and the branch ends; ``.plot()``.
    """
    b = Bifurcation(_sailcone._bifurcation(case, spin_min, spin_max, points, damping_gain))
    b._document_args = (case, spin_min, spin_max, points, damping_gain)
    return b


def equilibria(case, spin_ratio, verify=False, damping_gain=3e-3):
    """Every equilibrium of the sail normal at one spin, with its stability, as ``sailcone
    equilibria --spin R``.

    Parameters
    ----------
    case : Case
    spin_ratio : float
        omega_no/omega_o [-], the inertial spin over the orbit rate.
    verify : bool
        Also run the numerical engine (roots on the sphere, Hessian of V_2, eigenvalues) and
        compare, as ``--verify``; each equilibrium's ``numerical`` then holds the check.
    damping_gain : float
        k_d of Eq. (66) [N m s/rad] for the eigenvalue verdicts (default 3e-3, Figs. 5-7).

    Returns an EquilibriaResult: a list of Equilibrium (type, id, signed_id, cos_beta_sign,
    beta and phi [rad], n_L, omega_n [rad/s], margins [N m] of Eqs. 57-64, verdict, stable,
    method: closed forms, Eqs. 28-31 and margins 57-64, when the sun is on the orbit normal, else
    the numerical engine), whose ``to_dict()`` is the command's ``--json`` document and which
    prints as the command prints. The command writes no CSV: ``to_frame()`` raises TypeError.
    """
    return EquilibriaResult(_sailcone.equilibria(case, spin_ratio, verify, damping_gain),
                            _sailcone._equilibria_parts(case, spin_ratio, verify, damping_gain))


class EquilibriaResult(list):
    """``sailcone equilibria``: the equilibria at one spin, a list of Equilibrium; ``to_dict()``
    is the sailcone.equilibria document, ``repr`` the command's text."""

    def __init__(self, items, parts):
        super().__init__(items)
        self._document = parts["document"]
        self._text = parts["text"]

    def to_dict(self):
        """The JSON document, equal to ``sailcone equilibria --spin R --json``."""
        return dict(self._document)

    def __repr__(self):
        return self._text.rstrip("\n")

    __str__ = __repr__

    def to_frame(self):
        raise TypeError("sailcone equilibria writes no CSV: use to_dict(), or equilibria_grid(...).to_frame()")


@_fields(spin_ratio_min="spin_min", spin_ratio_max="spin_max")
def verify(case, mode="grid", spin_min=None, spin_max=None, points=2001, random_sets=0, seed=1,
           random_spins=4, damping_gain=3e-3):
    """The closed forms against the numerical engine (roots on the sphere, Hessian of V_2,
    eigenvalues of the damped linearization).

    mode "grid": over a spin grid of the case (``spin_min``, ``spin_max``, ``points``);
    mode "random": over ``random_sets`` seeded random parameter sets, ``random_spins`` spins each.
    Returns a VerificationResult: the sailcone.verification document (a dict: ``totals``,
    ``failures``...), printed as ``sailcone verify`` prints it.
    """
    return VerificationResult(_sailcone._verify(case, mode, spin_min, spin_max, points, random_sets, seed,
                                                random_spins, damping_gain))


def _angle(name, rad, deg):
    """One angle given in radians or under its _deg name [deg], as the CLI's --X and --X-deg."""
    if rad is not None and deg is not None:
        raise ValueError(f"{name}: give {name} or {name}_deg, not both")
    return float(_np.radians(deg)) if deg is not None else rad


def min_gain(case, target=None, beta=None, phi=None, spin_ratio=None, gain=None, unique_range=None,
             damping_gain=3e-3, branch_spin_ratios=None, beta_deg=None, phi_deg=None):
    """The least potential gain k_n (Eq. 70) that makes a target equilibrium stable.

    Parameters
    ----------
    case : Case
    target : str, optional
        Type with an optional sign of cos beta, e.g. "III.A.2+", "I.A", "II.A.1".
    beta, phi : float, optional
        The target's cone and clock angles [rad] (with a type III target, beta fixes its spin
        through Eqs. 28-30; beta and phi alone: any direction of Fig. 3); or ``beta_deg`` and
        ``phi_deg`` [deg], as ``--beta-deg``, ``--phi-deg``.
    spin_ratio : float, optional
        omega_no/omega_o [-]: the target type at that spin.
    gain : float, optional
        k_n [N m/rad] of the global picture; default 2 k_min.
    unique_range : (float, float), optional
        Search this k_n range [N m/rad] for a gain making the target the only stable one.
    damping_gain : float
        k_d [N m s/rad] of the eigenvalue check.
    branch_spin_ratios : array_like, optional
        Also k_min along every branch at these spins (``branches`` in the result).

    Returns
    -------
    dict
        The sailcone.min_gain document: ``k_min`` {value [N m/rad], closed_form {value,
        binding_condition}, numerical {hessian, eigenvalues}, agree, in_k_p}, ``target``,
        ``global_picture`` (the controlled equilibria at the gain), and ``branches``.
    """
    beta, phi = _angle("beta", beta, beta_deg), _angle("phi", phi, phi_deg)
    if branch_spin_ratios is not None:
        branch_spin_ratios = [float(x) for x in _np.asarray(branch_spin_ratios, dtype=float).ravel()]
    if unique_range is not None:
        unique_range = (float(unique_range[0]), float(unique_range[1]))
    return MinGainResult(_sailcone._min_gain(case, target, beta, phi, spin_ratio, gain, unique_range, damping_gain,
                                             branch_spin_ratios))


def robust_gain(case, uncertainty, pointing_tol_deg, target=None, beta=None, phi=None, spin_ratio=None,
                damping_gain=3e-3, beta_deg=None, phi_deg=None):
    """The least gain that keeps the target within ``pointing_tol_deg`` [deg] and stable over
    a box of uncertain parameters (tau_am, tau_sm, inertias, orbit rate, spin).

    ``uncertainty`` is a dict or a path in the schema of ``min-gain --uncertainty`` (each key
    {"relative": r} or {"min": a, "max": b}). Returns the sailcone.min_gain document with its
    ``robust`` part (gain, worst case, sampling confirmation, optimizer results). The target's
    angles in radians, or as ``beta_deg``, ``phi_deg`` [deg].
    """
    beta, phi = _angle("beta", beta, beta_deg), _angle("phi", phi, phi_deg)
    return MinGainResult(_sailcone._robust_gain(case, uncertainty, pointing_tol_deg, target, beta, phi, spin_ratio,
                                                damping_gain))


def simulate(config):
    """One attitude simulation (Eq. 1 with the torques of Eqs. 17, 19, 21 and the controls of
    Eqs. 65, 66, 70) of a ``simulate`` config (a dict or a path).

    Returns a Simulation, a dict of numpy arrays: ``t`` [s], ``t_orbits``, ``beta`` [rad],
    ``phi`` [rad], ``n_L`` (n x 3), ``omega_n`` [rad/s], ``tau_aero``, ``tau_solar``,
    ``tau_gravity``, ``tau_spin``, ``tau_damping``, ``tau_potential`` (n x 3, N m in L),
    ``reference_L``, ``pointing_error`` [rad], and ``metrics`` (the sailcone.simulation_metrics
    document); printed as the command prints it, ``to_frame()`` its trajectory.csv.
    """
    return Simulation(_sailcone._simulate(config))


def monte_carlo(config, runs=None, seed=None, threads=None, progress=None):
    """Monte Carlo of a simulation config with a ``simulation.monte_carlo`` section: ``runs``
    and ``seed`` override the config's; ``threads`` (default every core). The GIL is released
    and Ctrl-C stops it between runs (KeyboardInterrupt, nothing kept). Returns the
    sailcone.monte_carlo document (distributions of every metric, one record per run).
    ``progress(done, total)``, when given, is called as runs finish (on the calling thread).
    """
    return MonteCarloResult(_sailcone._monte_carlo(config, runs, seed, threads, progress))


def trade(config, threads=None, progress=None):
    """A trade study of a ``trade`` config (dict or path), in memory.

    Returns (records, summary): the records as a pandas DataFrame when pandas is installed,
    else a numpy structured array, one row per design point with exactly the columns of the
    command's ``points.csv``, under its names and units (``altitude_m``, ``tau_am_N_m``,
    ``target_k_min_N_m_per_rad``, ...; docs/reference/outputs.md), from the same text; and the
    sailcone.trade.summary document as a dict. Ctrl-C stops it between chunks;
    ``progress(done, total)``, when given, is called with the points done between chunks.
    """
    d = _sailcone._trade(config, threads, progress)
    return records_frame(_csv_columns(d["csv_header"], d["csv_rows"])), TradeSummary(d["summary"])


def linearize(config, spin_ratio=None, target=None):
    """The linear model of every equilibrium of a ``simulate`` config (dict or path) with its
    controls (Eqs. 65, 66, 70): the reduced dynamics (Eqs. 1-10) in a cone/clock chart at the
    equilibrium, loop broken at the control-torque input (``A = A_open - B K``).

    Parameters
    ----------
    spin_ratio : float, optional
        omega_n/omega_o [-] of the equilibria (default: the spin set point, else
        ``simulation.initial.spin_ratio``), as ``linearize --spin``.
    target : str, optional
        Only this equilibrium (``"III.A.2+"``), as ``linearize --target``.

    Returns a dict: ``equilibria`` (each with ``id``, ``A``, ``B``, ``C``, ``D``, ``A_open``,
    ``K`` as numpy arrays in SI units and seconds, ``state_names``, ``input_names``,
    ``output_names`` and ``modes``: columns ``eigenvalue`` [1/s, complex],
    ``natural_frequency`` [rad/s], ``natural_frequency_per_orbit`` [-], ``damping_ratio`` [-],
    ``time_to_half_orbits``, ``time_to_double_orbits`` [orbits; NaN where not defined],
    ``name``), ``responses`` (sun off the normal: ``monodromy``, ``period`` [s] and the Floquet
    ``modes``), ``primary`` (the index linear.mat holds at top level) and ``document`` (the
    sailcone.linear JSON document as a dict). A Linearization: printed as the command prints
    it, ``to_frame()`` its modes.csv.
    """
    return Linearization(_sailcone._linearize(config, spin_ratio, target))


def root_locus(config, gain, from_, to, points=200, target=None, spin_ratio=None):
    """The eigenvalues of one equilibrium's linear model as ``gain`` (``"damping_gain"``
    [N m s/rad], ``"potential_gain"`` [N m/rad] or ``"spin_gain"`` [N m s]) runs log-spaced
    from ``from_`` to ``to``, as ``sailcone root-locus``.

    Returns a dict: ``gain`` (n,), ``eigenvalues`` (n x states, complex, 1/s),
    ``least_damping_ratio`` (n,), ``spectral_abscissa`` (n,) [1/s], ``crossings`` (each
    ``gain``, ``frequency`` [rad/s], ``kind`` "hopf" or "real", ``stabilizing``), ``target``
    and ``document`` (sailcone.root_locus). A RootLocus: printed as the command prints it,
    ``to_frame()`` its root_locus.csv.
    """
    return RootLocus(_sailcone._root_locus(config, gain, from_, to, points, target, spin_ratio))


def periodic(config, progress=None, threads=None):
    """The orbit-periodic responses of a ``simulate`` config (dict or path) with the sun off the
    orbit normal or a misaligned control torque, as ``sailcone periodic FILE --json``: each
    unperturbed equilibrium continued into a response, its Floquet multipliers and verdict, the
    pointing error along it [deg] and the response the simulation settles on.

    Returns a PeriodicResult: the ``sailcone.periodic`` document (a dict: the same keys and
    numbers the command prints with --json), printed as the command prints it, ``to_frame()``
    its periodic.csv. A tilted misalignment or an asymmetric body has no orbit-periodic
    response: then a QuasiPeriodicResult (``sailcone.quasi_periodic``: the invariant torus, with
    its normal Lyapunov exponents and statistics, and a long simulation's statistics and largest
    Lyapunov exponent), as the command gives.
    ``progress(done, total)``, when given, is called between the starts (from the thread that
    finished one). ``threads``: how many threads the starts run on (default: every core; the
    result is the same for any count), as ``--threads``.
    """
    parts = _sailcone._periodic(config, progress, threads)
    if parts["document"].get("schema") == "sailcone.quasi_periodic":
        return QuasiPeriodicResult(parts)
    return PeriodicResult(parts)


@_fields(**{"from": "from_"})
def continue_response(config, parameter, from_, to, start=None, max_points=None, max_step=None, progress=None,
                      all_branches=False, parameter2=None, follow=None, from2=None, to2=None,
                      switch_at_period_doubling=False, points=None):
    """One periodic response (or, with the sun on the normal, one equilibrium) followed in one
    config key, as ``sailcone continue FILE --parameter KEY --from A --to B --json``:
    pseudo-arclength continuation with folds, period doublings, Neimark-Sacker and Hopf points
    located on the way.

    Parameters
    ----------
    parameter : str
        The config key path (``"simulation.controls.damping_gain"``); ``from_`` and ``to`` are
        in that key's own unit (degrees under ``*_deg`` keys).
    start : str, optional
        An equilibrium id (``"III.A.2+"``) or the index of a response of :func:`periodic`, as
        ``--start``; default the response the simulation settles on.
    max_points, max_step : as ``--max-points``, ``--max-step`` (default 200 points; with
        ``all_branches`` 5000 per branch, and the step at most 0.02).
    progress : callable, optional
        Called as ``progress(done, total)`` between the steps (on the calling thread, with the
        GIL); an exception it raises stops the call and is raised.
    all_branches : bool
        As ``--all-branches``: every branch of equilibria reachable from the start (every
        equilibrium at ``from_``, or the one ``start`` names), switching at every branch point
        and border collision at the kinks of the torques (sun on the normal, no misalignment).

    parameter2, follow, from2, to2 : as ``--parameter2``, ``--follow``, ``--from2``, ``--to2``:
        the first ``follow`` point (``"hopf"``, the default, with the sun on the normal;
        ``"neimark_sacker"`` with it off; ``"fold"`` in either case) on the branch in ``parameter``,
        followed in both keys (``from2``, ``to2``: the second key's range; default its config
        value v +- max(|v|, 1)). Default 100 points each way, steps of at most 0.05.
    points : int, optional
        As ``--points``: on a quasi-periodic config (a torque tilt), the tori, equally spaced from
        ``from_`` to ``to`` (default 41); then a TorusContinuationResult is returned.
    switch_at_period_doubling : bool
        As ``--switch-at-period-doubling``: at every period doubling found, the branch of
        responses of twice the period born there, followed over the range with its own Floquet
        multipliers (the document's ``doubled_branches``; ``to_frame()`` gains ``period_orbits``).

    Returns a ContinuationResult: the ``sailcone.continuation`` document (a dict), printed as
    the command prints it, ``to_frame()`` its continuation.csv; with ``all_branches`` an
    EquilibriumBranchesResult (``sailcone.equilibrium_branches``, ``to_frame()``
    all_branches.csv); with ``parameter2`` a BifurcationCurveResult
    (``sailcone.bifurcation_curve``, ``to_frame()`` bifurcation_curve.csv).
    """
    start_text = "" if start is None else str(start)
    if parameter2 is not None or follow is not None or from2 is not None or to2 is not None:
        if parameter2 is None:
            raise ValueError("parameter2: follow, from2 and to2 need it")
        if all_branches:
            raise ValueError("all_branches: not with parameter2")
        if switch_at_period_doubling:
            raise ValueError("switch_at_period_doubling: on one branch of periodic responses only, not with parameter2")
        return BifurcationCurveResult(_sailcone._continue_bifurcation_curve(
            config, parameter, from_, to, parameter2, "hopf" if follow is None else follow, from2, to2, start_text,
            100 if max_points is None else max_points, 0.05 if max_step is None else max_step, progress))
    if max_step is None:
        max_step = 0.1
    if all_branches:
        if switch_at_period_doubling:
            raise ValueError("switch_at_period_doubling: on one branch of periodic responses only, not with "
                             "all_branches")
        return EquilibriumBranchesResult(_sailcone._continue_all_branches(
            config, parameter, from_, to, start_text, 5000 if max_points is None else max_points, max_step,
            progress))
    parts = _sailcone._continue_response(config, parameter, from_, to, start_text,
                                         200 if max_points is None else max_points, max_step,
                                         progress, bool(switch_at_period_doubling), 41 if points is None else points)
    if parts["document"].get("schema") == "sailcone.torus_continuation":
        return TorusContinuationResult(parts)
    return ContinuationResult(parts)


def min_damping(config, gain_from=None, gain_to=None, rotation_from=None, rotation_to=None, points=13,
                max_points=400, rotation_from_deg=None, rotation_to_deg=None, progress=None):
    """The least damping gain k_d [N m s/rad] that keeps the control target stable, for the
    config's misalignment or over a sweep of control-torque rotations about n (the stability
    boundary), as ``sailcone min-damping FILE --json``.

    Parameters
    ----------
    gain_from, gain_to : float, optional
        The k_d range searched [N m s/rad] (``--gain-from``, ``--gain-to``; defaults as there).
    rotation_from, rotation_to : float, optional
        The rotations swept [rad], ``points`` of them; or ``rotation_from_deg`` and
        ``rotation_to_deg`` [deg] as ``--rotation-from``, ``--rotation-to``.
    progress : callable, optional
        Called as ``progress(done, total)`` between the steps (on the calling thread, with the
        GIL); an exception it raises stops the call and is raised.

    On a config with a torque tilt the target is the invariant torus (``target_kind``
    ``invariant_torus``), lost where its largest normal Lyapunov exponent crosses zero.

    Returns a MinDampingResult: the ``sailcone.min_damping`` document (a dict), printed as the
    command prints it, ``to_frame()`` its min_damping.csv.
    """
    if (rotation_from is not None and rotation_from_deg is not None) or (
            rotation_to is not None and rotation_to_deg is not None):
        raise ValueError("rotation_from/rotation_to: give the radians or the _deg form, not both")
    lo = rotation_from_deg if rotation_from is None else float(_np.degrees(rotation_from))
    hi = rotation_to_deg if rotation_to is None else float(_np.degrees(rotation_to))
    if (lo is None) != (hi is None):
        raise ValueError("rotation_from/rotation_to: give both for a boundary, or neither")
    rotations = [] if lo is None else _sailcone._rotation_sweep(float(lo), float(hi), int(points))
    return MinDampingResult(_sailcone._min_damping(config, 0.0 if gain_from is None else gain_from,
                                                   0.0 if gain_to is None else gain_to, rotations, max_points,
                                                   progress))


@_fields(**{"from": "from_"})
def season(config, step_days=1.0, from_=None, to=None, uncertainty=None, pointing_tol=None,
           pointing_tol_deg=None, progress=None):
    """A mission's season, as ``sailcone season FILE --json``: the config's placed orbit over
    a span of dates (the real sun, J2 node drift, eclipses), the response followed from date to
    date with its stability, pointing error [deg] and raising rate [km/day]. A quasi-periodic
    config (a torque tilt, a body that is not axisymmetric) is followed by its invariant torus:
    the document then has ``quasi_periodic`` and each record its ``torus``.

    Parameters
    ----------
    step_days : float
        Days between dates, in [1/24, 366] (``--step-days``).
    from_, to : str, optional
        ISO 8601 UTC dates (default ``orbit.epoch`` and a year after).
    uncertainty : dict or path, optional
        An uncertainty box: the robust gain of the control target at each date, with
        ``pointing_tol`` [rad] or ``pointing_tol_deg`` [deg] (``--uncertainty``, ``--pointing-tol``).
    progress : callable, optional
        Called as ``progress(done, total)`` between the steps (on the calling thread, with the
        GIL); an exception it raises stops the call and is raised.

    Returns a SeasonResult: the ``sailcone.season`` document (a dict), printed as the command
    prints it, ``to_frame()`` its season.csv.
    """
    if pointing_tol is not None and pointing_tol_deg is not None:
        raise ValueError("pointing_tol: give pointing_tol or pointing_tol_deg, not both")
    tol = float(_np.radians(pointing_tol_deg)) if pointing_tol_deg is not None else pointing_tol
    return SeasonResult(_sailcone._season(config, step_days, from_ or "", to or "", uncertainty, tol, progress))


def report(config, out="report", points=801, threads=None, progress=None):
    """The design-review page of a config file, as ``sailcone report FILE --out DIR``: the
    verdict, the case and its coefficients, the assumptions, the equilibria against spin
    (Eqs. 28-31, 57-64), k_min (Eq. 70), and as the config has them the simulation, periodic
    responses, season, Monte Carlo, minimum damping and trade study, in one self-contained
    ``report.html`` with its figures beside it.

    Parameters
    ----------
    config : str or path
        The config file (the page names it and its SHA-256).
    out : str or path
        The directory, made if missing; its files are replaced (the command line refuses an
        existing set without ``--force`` and writes a manifest; this call does neither).
    points : int
        Spin grid of the diagram and the k_min curves, 2 to 100000 (``--points``).
    threads : int, optional
        The trade study's threads (``--threads``; default every core).
    progress : callable, optional
        ``progress(done, total)`` between the sections.

    Returns a dict: ``path`` (report.html), ``files`` written, ``figures`` inlined, and whether
    the config had a ``simulation`` and a ``trade`` section.
    """
    if not isinstance(config, (str, _os.PathLike)):
        raise ValueError("config: the report reads a config file; give its path")
    return _sailcone._report(_os.fspath(config), _os.fspath(out), int(points), threads, progress)


def params(case):
    """The derived quantities of a Case with their units (``sailcone params --json``): the
    coefficients of Eqs. (17)-(24), the ratios, the environment; a Params (a dict, printed as
    the command prints it)."""
    return Params(_sailcone._params(case))


def init(kind, path=None):
    """A template config that runs as it is (``sailcone init KIND``): ``kind`` one of
    ``TEMPLATE_KINDS``. Returns the JSON text; with ``path`` also writes it there (refusing an
    existing file) and returns the command that runs it."""
    text, command = _sailcone._init(kind)
    if path is None:
        return text
    with open(path, "x", encoding="utf-8") as f:  # "x": an existing file is refused (FileExistsError)
        f.write(text)
    return command.replace("FILE", str(path))

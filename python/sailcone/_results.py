"""The results of sailcone's jobs: each the command's JSON document (a dict: ``r["k"]``, also
``r.k``, and ``r.to_dict()``), with its printed summary as ``repr`` and its CSV file as a
pandas DataFrame (``r.to_frame()``, the file's own columns)."""

from ._tables import Table, _pandas, csv_columns


class Result(dict):
    """A job's result: the command's JSON document (the same keys and numbers as its
    ``--json``), readable as attributes; ``repr`` is what the command prints; ``to_frame()``
    the rows of the CSV file the command writes, under the file's column names."""

    _csv_name = "the CSV"

    def __init__(self, parts):
        super().__init__(parts["document"])
        self._text = parts["text"]
        self._csv = parts["csv"]

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(f"{type(self).__name__} has no field {name!r}; it has {', '.join(self)}") from None

    def __dir__(self):
        return sorted(set(super().__dir__()) | {k for k in self if k.isidentifier()})

    def __repr__(self):
        return self._text.rstrip("\n")

    __str__ = __repr__

    def to_dict(self):
        """The JSON document as a plain dict, equal to the command's ``--json`` output."""
        return dict(self)

    def columns(self):
        """The CSV file's columns as numpy arrays, under its names (numbers float64, an empty
        cell NaN; true/false bool; the rest str)."""
        lines = self._csv.splitlines(keepends=True)
        if not lines:
            return {}
        return csv_columns(lines[0], lines[1:])

    def to_frame(self):
        """The CSV file's rows as a pandas DataFrame, its columns exactly the file's (pandas is
        optional: an ImportError says how to install it)."""
        if not self._csv:
            raise TypeError(f"{type(self).__name__}: its command writes no CSV file; the document is to_dict()")
        return _pandas("to_frame()").DataFrame(self.columns())


class PeriodicResult(Result):
    """``sailcone periodic``: the orbit-periodic responses and their Floquet stability.

    Fields: ``periodic_orbits`` (each with ``period`` [s], ``continues``, ``floquet_multipliers``,
    ``max_multiplier_modulus`` [-], ``stable``, ``verdict``, ``pointing_error_mean_deg``,
    ``pointing_error_max_deg``, ``pointing_error_peak_to_peak_deg`` [deg], ``samples``),
    ``lost``, ``orbit_period`` [s], ``units``. ``to_frame()``: periodic.csv.
    """


class QuasiPeriodicResult(Result):
    """``sailcone periodic`` on a config whose response is not orbit-periodic (a tilted control
    torque, a body that is not axisymmetric): the invariant torus and a long simulation, as
    ``method`` says. The long simulation's fields: ``converged``, ``verdict`` (stable, chaotic,
    not_converged), ``pointing_error_mean_deg``, ``pointing_error_max_deg``,
    ``pointing_error_peak_to_peak_deg`` [deg], ``lyapunov_exponent_per_orbit`` [1/orbit],
    ``windows``. ``torus`` (a dict): ``termination`` (converged, newton_failed, not_resolved),
    ``converged``, ``nodes``, ``residual``, ``off_node_error``, ``rotation_number_turns_per_orbit``,
    ``spin_frequency_rad_per_s``, ``normal_exponents_per_orbit``, ``normal_multiplier_moduli``,
    ``stable``, ``pointing_error_mean_deg``, ``pointing_error_max_deg``,
    ``pointing_error_peak_to_peak_deg`` [deg] and ``circle`` (each node's ``theta_rad``, ``n_L``).
    ``to_frame()``: periodic.csv (the last window's samples).
    """


class TorusContinuationResult(Result):
    """``sailcone continue`` on a quasi-periodic config (a torque tilt): the invariant torus
    followed in one config key. Fields: ``parameter``, ``from``, ``to``, ``start`` (the long
    simulation it began from), ``points`` (each ``parameter``, ``termination``, ``nodes``,
    ``rotation_number_turns_per_orbit``, ``normal_exponents_per_orbit`` [1/orbit], ``stable``,
    ``pointing_error_mean_deg``, ``pointing_error_max_deg``, ``pointing_error_peak_to_peak_deg``
    [deg]), ``stability_changes`` (each ``type``: torus_neimark_sacker or torus_real_multiplier;
    ``parameter``, ``loses_stability``, ``exponents_at_zero``), ``stop_reason``. ``to_frame()``:
    continuation.csv.
    """


class ContinuationResult(Result):
    """``sailcone continue``: a response (or an equilibrium) followed in one config key.

    Fields: ``parameter``, ``points`` (each ``parameter`` in the key's unit,
    ``pointing_error_mean_deg`` [deg], ``floquet_multipliers``, ``verdict``), ``bifurcations``
    (``type``: fold, branch_point, period_doubling, neimark_sacker, hopf; ``parameter``; at a Hopf point
    ``lyapunov_coefficient`` and ``criticality``, at a Neimark-Sacker point
    ``neimark_sacker_coefficient``, ``criticality`` and ``resonance``, at a period doubling
    ``period_doubling_coefficient`` (> 0 supercritical) and ``criticality``). With
    ``switch_at_period_doubling``: ``doubled_branches`` (each ``bifurcation``, ``subharmonic`` 2,
    ``start_parameter``, ``points``, ``bifurcations``, ``stop_reason``, or ``failure``).
    ``to_frame()``: continuation.csv.
    """


class BifurcationCurveResult(Result):
    """``sailcone continue --parameter2 K2 --follow hopf``: a bifurcation point followed in two
    config keys. Fields: ``parameter``, ``parameter2``, ``follow``, ``start`` (``p1``, ``p2``),
    ``points`` (each ``p1``, ``p2`` in the keys' units, ``type``, ``eigenvalues``
    [lambda/omega_o], ``frequency`` [rad/s], ``lyapunov_coefficient`` (its sign: < 0
    supercritical), ``n_L``), ``codim2`` (``type``: generalized_hopf, bogdanov_takens, zero_hopf,
    double_hopf, cusp; ``p1``, ``p2``). A Neimark-Sacker curve's points have ``multipliers``
    ([re, im]), ``theta`` [rad], ``lyapunov_coefficient`` (d of the period map's normal form)
    and ``criticality``; its ``codim2`` types are resonance_1_1 ... resonance_1_4, chenciner,
    fold_neimark_sacker, flip_neimark_sacker, double_neimark_sacker. A fold curve of the forced
    case's points have ``multipliers`` (one at +1) and ``fold_coefficient``; its ``codim2``
    types are cusp, resonance_1_1, fold_flip, fold_neimark_sacker. A nonsmooth-fold curve
    (``follow="nonsmooth_fold"``, equilibria on a kink of the torques) has points of ``type``
    nonsmooth_fold or border_crossing (Feigin's condition), with ``eigenvalues`` (the side where
    the kink function is positive) and ``eigenvalues_negative_side``; its ``codim2`` types are
    boundary_fold and boundary_hopf. ``to_frame()``: bifurcation_curve.csv.
    """


class VerificationResult(Result):
    """``sailcone verify``: the closed forms against the numerical engine. Fields: ``mode``,
    ``method``, ``totals`` (spins, equilibria matched, verdicts compared and agreeing, marginal
    cases, ``all_agree``), ``failures`` (each with a reproducing ``config`` and
    ``spin_ratio``), ``all_agree``. The command writes no CSV: to_frame() raises TypeError.
    """


class EquilibriumBranchesResult(Result):
    """``sailcone continue --all-branches``: every branch of equilibria reachable from the start.

    Fields: ``branches`` (each ``label``, ``sliding_on`` (the kinks it lies on), ``from_event``,
    ``stop_reason``, ``points``: ``parameter`` in the key's unit, ``n_L`` [-] (r, v, o),
    ``beta``, ``phi`` [rad], ``id``, ``verdict``, ``max_real_part`` [Re(lambda)/omega_o],
    ``min_hessian_N_m`` [N m], ``event``), ``events`` (``type``: fold, branch_point, hopf,
    border_collision, border_crossing, nonsmooth_fold; ``kink``; ``parameter``; ``branches``).
    ``to_frame()``: all_branches.csv.
    """


class MinDampingResult(Result):
    """``sailcone min-damping``: the least damping gain k_d [N m s/rad] that keeps the target
    stable, per misalignment rotation. Fields: ``points`` (``misalign_rotation_deg`` [deg],
    ``damping_gain_min`` [N m s/rad], ``status``, ``loss``), ``gain_range``. ``to_frame()``:
    min_damping.csv.
    """


class SeasonResult(Result):
    """``sailcone season``: a placed orbit over a span of dates. Fields: ``records`` (each
    ``date``, ``sun_angle_to_orbit_normal_deg``, ``solar_beta_angle_deg``, ``eclipse_fraction``,
    ``found``, ``pointing_error_*_deg`` [deg], ``stable``, ``raise_rate_km_per_day``
    [km/day]), ``events``, ``lost_intervals``, ``unstable_intervals``, ``summary`` (with the
    worst dates). ``to_frame()``: season.csv.
    """


class MonteCarloResult(Result):
    """``sailcone simulate --monte-carlo``: the runs of a Monte Carlo study. Fields: the
    distributions of every metric and ``runs`` (one record each). ``to_frame()``:
    monte_carlo.csv.
    """


class MinGainResult(Result):
    """``sailcone min-gain``: the least potential gain k_n [N m/rad] (Eq. 70) that makes the
    target stable. Fields: ``k_min`` (``value`` [N m/rad], ``method``, ``closed_form``
    {``value``, ``binding_condition``}, ``numerical`` {``hessian``, ``eigenvalues``}, ``agree``,
    ``in_k_p``), ``target``, ``global_picture``, with branch_spin_ratios ``branches``, with an
    uncertainty box ``robust`` (``gain``, ``worst_case``, ``confirmation``). The command writes
    no CSV: to_frame() raises TypeError.
    """


class Simulation(Table):
    """``sailcone simulate``: one attitude run, as numpy columns over its samples: ``t`` [s],
    ``t_orbits`` [-], ``beta``, ``phi`` [rad], ``n_L`` (n x 3, LVLH), ``omega_n`` [rad/s], the
    torques ``tau_aero``, ``tau_solar``, ``tau_gravity``, ``tau_spin``, ``tau_damping``,
    ``tau_potential`` (n x 3, N m in L), ``pointing_error`` [rad] from ``reference_L``, and
    ``metrics`` (the sailcone.simulation_metrics document). ``repr`` is what the command prints;
    ``to_frame()`` its trajectory.csv, under the file's column names.
    """

    def __init__(self, d):
        self._text = d.pop("text")
        self._csv = d.pop("csv")
        super().__init__(d)

    def __repr__(self):
        return self._text.rstrip("\n")

    def columns_1d(self):
        lines = self._csv.splitlines(keepends=True)
        return csv_columns(lines[0], lines[1:])


class _Arrays(dict):
    """A job's numpy results (a dict, fields also as attributes) with the command's printed
    text (repr) and CSV file (to_frame())."""

    def __init__(self, d):
        self._text = d.pop("text")
        self._csv = d.pop("csv")
        super().__init__(d)

    __getattr__ = Result.__getattr__
    __dir__ = Result.__dir__
    __repr__ = Result.__repr__
    __str__ = Result.__repr__
    columns = Result.columns
    to_frame = Result.to_frame


class Linearization(_Arrays):
    """``sailcone linearize``: the linear model of each equilibrium (``equilibria``: ``A``, ``B``,
    ``C``, ``D``, ``A_open``, ``K`` in SI units, ``modes``), the periodic responses' Floquet
    ``responses``, ``primary`` and the sailcone.linear ``document``. ``to_frame()``: modes.csv.
    """


class RootLocus(_Arrays):
    """``sailcone root-locus``: ``gain``, ``eigenvalues`` [1/s], ``least_damping_ratio``,
    ``spectral_abscissa`` [1/s], ``crossings``, ``target`` and the sailcone.root_locus
    ``document``. ``to_frame()``: root_locus.csv.
    """


class Params(Result):
    """``sailcone params``: the derived quantities of a case with their units (the coefficients
    of Eqs. 17-24, the ratios, the environment). The command writes no CSV."""


class TradeSummary(Result):
    """``sailcone trade``'s summary.json (the rankings, the stable classes, the map slice and its
    warnings), printed as the command prints it. The points themselves are trade()'s records."""

"""Each run parameter is declared once (relnet.params): the command line's options, the
experiment scripts' and the settings' checks are all built from the declaration."""
import argparse
import ast
import contextlib
import io
import json
import re
import runpy
import subprocess
import sys
from pathlib import Path

import pytest

from relnet.cli.parsers import SCHEDULE_PREFIX, build_parser
from relnet.control.plant import OPTION_PREFIX, plant_class, plant_from_options, plant_names
from relnet.control.schedules import DURATIONS, EXPERIMENTS, Step
from relnet.control.settings import SWEEP_ENGINE, LoopSettings, OpenLoopSettings
from relnet.pid.settings import TERM_GAINS
from relnet.errors import UsageError
from relnet.network.extensions import OPTION_PREFIX as CONTROL_PREFIX
from relnet.network.extensions import control_from_options, installed_settings
from relnet.params import Param, declaration, declared, settings_from

ROOT = Path(__file__).resolve().parents[1]
#: Options that set no run parameter: what a command prints and writes.
OUTPUT = {"save", "quiet", "json", "help"}
#: The open loop's own choice of pairs (not settings: the points it holds).
POINTS = {"a", "b", "grid", "random"}
#: ``--calibrate``: measure the calibration now, into ``--calibration FILE`` if given.
MEASURE_NOW = {"calibrate"}


def _subparser(parser, *path):
    for name in path:
        sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        parser = sub.choices[name]
    return parser


def _options(parser):
    """``{dest: the action of its declared flag}`` (a shorthand, such as ``--raw`` for
    ``--calibration raw``, sets the same dest and is not counted apart)."""
    options = {}
    for a in parser._actions:
        if a.option_strings and type(a) is not argparse._StoreConstAction:
            options.setdefault(a.dest, a)
    return options


@pytest.mark.parametrize("kind", ["openloop", "step", "dtp", "sine"])
def test_every_settings_field_has_one_option_with_its_default_and_every_option_a_field(kind):
    parser = _subparser(build_parser(), "run", kind)
    options = _options(parser)
    settings = OpenLoopSettings if kind == "openloop" else LoopSettings
    schedule = EXPERIMENTS[kind].schedule if kind != "openloop" else None
    expected = {name: default for name, _, default in declared(settings)}
    if kind != "openloop":
        expected["duration_s"] = DURATIONS[kind]       # each experiment's own length
    if schedule is not None:
        expected.update({SCHEDULE_PREFIX + name: default
                         for name, _, default in declared(schedule)})
    if kind != "openloop":           # and every plant's and controller's own
        expected.update({OPTION_PREFIX + name: default for plant in plant_names()
                         for name, _, default in declared(plant_class(plant))})
        expected.update({CONTROL_PREFIX + name: default for cls in installed_settings()
                         for name, _, default in declared(cls)})
    for dest, default in expected.items():
        assert dest in options, f"{kind}: no option sets {dest}"
        action = options[dest]
        assert action.default == default, (kind, dest, action.default, default)
    strings = [s for a in parser._actions for s in a.option_strings]
    assert len(strings) == len(set(strings))
    stray = (set(options) - set(expected) - OUTPUT - MEASURE_NOW
             - (POINTS if kind == "openloop" else set()))
    assert not stray, f"{kind}: options that map to no field: {sorted(stray)}"


def test_each_option_is_the_declared_flag_and_its_help_says_the_default():
    parser = _subparser(build_parser(), "run", "step")
    options = _options(parser)
    for name, p, default in declared(LoopSettings):
        assert options[name].option_strings[0] == p.flag
        if p.kind in (int, float) and default is not None and name != "duration_s":
            assert f"default {default:g}" in options[name].help, name


@pytest.mark.parametrize("name, value, said", [
    ("kp", -1.0, "--kp -1.0: a number > 0"),
    ("dt_ms", 2.0, "--dt 2.0: a number above 0, at most 1 ms"),
    ("seed", 2 ** 40, "--seed 1099511627776: a whole number from 0 to 4294967295"),
    ("n", 2.5, "--n 2.5: a whole number from 3 to 64"),
    ("tau_s", float("nan"), "--tau nan"),
    ("engine", "gpu", "--engine 'gpu': one of runtime, standalone"),
    ("without", "twin,bogus", "--without bogus: unknown; one of twin"),
    ("disturbance_deg_s", 150.0, "--disturbance 150.0: a number from -100 to 100 deg/s"),
    ("friction_n_m", -0.1, "--friction -0.1: a number from 0 to 1000 N m"),
    ("chip_seed", -1, "--chip -1"),
])
def test_a_value_out_of_its_declared_range_is_refused_naming_the_flag(name, value, said):
    with pytest.raises(UsageError) as err:
        LoopSettings.from_json({name: value})
    assert str(err.value).startswith(said)


def test_the_declaration_coerces_and_a_check_reads_like_its_help():
    p = Param("--x", "a thing", kind=int, low=1, high=3)
    assert p.check(2.0) == 2 and isinstance(p.check(2.0), int)
    for bad in (True, 2.5, "2", None, 4, 0):
        with pytest.raises(UsageError, match="--x"):
            p.check(bad)
    assert Param("--y", "optional", optional=True).check(None) is None
    assert Param("--w", "list", kind=tuple, choices=("u", "v")).check(" u, v ") == ("u", "v")


def _parsed(*argv):
    return build_parser().parse_args(["run", "step", *argv])


def _loop(args):
    """The closed loop's settings from its parsed options, as ``relnet run`` reads them."""
    return settings_from(LoopSettings, args, plant=plant_from_options(args),
                         control=control_from_options(args))


def test_a_shorthand_sets_its_field_and_excludes_the_flag():
    assert _parsed("--raw").calibration == "raw"
    assert _parsed().calibration == LoopSettings.calibration == "auto"
    with pytest.raises(SystemExit):
        _parsed("--raw", "--calibration", "somewhere")


def test_the_chip_is_its_own_option_independent_of_the_noise_seed():
    assert settings_from(LoopSettings, _parsed("--seed", "2")).chip_seed == 1
    chip2 = settings_from(LoopSettings, _parsed("--seed", "2", "--chip", "2"))
    assert (chip2.seed, chip2.chip_seed) == (2, 2)
    # the former spelling still names the chip
    assert settings_from(LoopSettings, _parsed("--chip-seed", "3")).chip_seed == 3


def test_the_reference_terms_have_their_own_gains():
    given = _loop(_parsed("--controller", "pid")).control
    assert (given.ki, given.kd) == (None, None)        # until resolved: frozen settings
    spiking = given.resolved("pid")
    reference = _loop(_parsed("--controller", "pid", "--terms", "reference")).control
    reference = reference.resolved("pid")
    assert (spiking.ki, spiking.kd) == (TERM_GAINS["spiking"]["ki"],
                                        TERM_GAINS["spiking"]["kd"])
    assert (reference.ki, reference.kd) == (TERM_GAINS["reference"]["ki"],
                                            TERM_GAINS["reference"]["kd"])
    assert reference.ki != spiking.ki


@pytest.mark.parametrize("argv, said", [
    (("--disturbance-from", "3"), "--disturbance-from 3: there is no disturbance"),
    (("--terms", "reference"), "--terms is an option of --controller pd, pi, pid, not of "
                               "--controller p"),
    (("--ki", "3"), "--ki is an option of --controller pd, pi, pid"),
    (("--controller", "pd", "--ki", "3"), "--ki 3: the PD controller has no I term"),
])
def test_an_option_that_would_do_nothing_is_refused(argv, said):
    with pytest.raises(UsageError, match=said):
        _loop(_parsed(*argv))


def test_a_schedule_is_read_from_its_declared_options():
    step = settings_from(Step, _parsed("--from", "0.2", "--to", "0.6", "--onset", "2"),
                         prefix=SCHEDULE_PREFIX)
    assert (step.start, step.end, step.onset_s) == (0.2, 0.6, 2.0)
    assert declaration(Step, "start").flag == "--from"


def _printed_by(code):
    """The JSON lines ``code`` prints, run in a new interpreter from the repository."""
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, check=True)
    return [json.loads(line) for line in out.stdout.splitlines()]


def test_the_scripts_share_the_command_lines_defaults():
    """An experiment script's --workers, --engine and --profile are the CLI's (the
    sweeps' engine: auto, resolved to the one it picks)."""
    code = ("import sys; sys.argv = ['step_response.py']; sys.path.insert(0, 'experiments')\n"
            "import os, json, _common\n"
            "a = _common.parse(open('experiments/step_response.py').read().split('\"\"\"')[1],"
            " calibrate=True, controller=True)\n"
            "print(json.dumps([a.workers, a.engine, a.profile, a.chips, a.trials, "
            "os.cpu_count()]))")
    workers, engine, profile, chips, trials, cores = _printed_by(code)[0]
    assert workers == max(1, cores or 1)
    assert (engine, profile) == (LoopSettings(engine=SWEEP_ENGINE).resolved().engine, LoopSettings.profile)
    assert (chips, trials) == (1, 3)


def test_a_scripts_compiled_experiments_share_one_pool_until_it_ends():
    """As ``relnet reproduce``: one local pool for every compiled experiment of a script
    on several workers, none for a runtime one, and the pool shut when the script ends."""
    code = ("import sys, json; sys.path.insert(0, 'experiments')\n"
            "from argparse import Namespace\n"
            "import _common\n"
            "args = Namespace(scheduler=None, workers=2)\n"
            "seen = []\n"
            "def main():\n"
            "    a = _common.executor(args, 'standalone')\n"
            "    b = _common.executor(args, 'standalone')\n"
            "    seen.append(a)\n"
            "    print(json.dumps([a is b, a is not None,\n"
            "        _common.executor(args, 'runtime') is None,\n"
            "        _common.executor(args) is None]))\n"
            "_common.run(main)\n"
            "try:\n"
            "    seen[0].submit(print)\n"
            "    closed = False\n"
            "except RuntimeError:\n"
            "    closed = True\n"
            "print(json.dumps([closed, _common._EXECUTORS == {}]))\n")
    (shared, made, runtime_none, default_none), closed = _printed_by(code)
    assert shared and made and runtime_none and default_none
    assert closed == [True, True]


@pytest.mark.slow
def test_run_step_with_another_noise_seed_runs_chip_1_and_chip_2_when_asked(tmp_path):
    def chip_of(*argv):
        out = subprocess.run(
            [str(Path(sys.executable).with_name("relnet")), "run", "step", "--duration", "0.3",
             "--raw", "--quiet", "--json", *argv], cwd=tmp_path, capture_output=True,
            text=True, check=True)
        return json.loads(out.stdout)["settings"]
    assert chip_of("--seed", "2")["chip_seed"] == 1
    assert chip_of("--seed", "2", "--chip", "2")["chip_seed"] == 2


#: Where an entry point takes another default than the declaration's, on purpose, the
#: same everywhere: the sweeps' engine (auto) and the latency probe's gain.
OWN_DEFAULTS = {"--engine": "auto", "--kp": "50"}


def _own_default(where, flag):
    """The default an entry point sets itself, from where it is set, not written again:
    ``relnet run KIND --duration`` the experiment's length (its registry entry), ``relnet
    bench --duration`` the bench's, a script's ``--trials`` and ``--chips`` what it passes
    to ``_common.parse`` (or parse's own); None where it sets none of its own."""
    from relnet.cli.parsers import BENCH_DURATION_S
    from relnet.control.schedules import EXPERIMENTS
    words = where.split()
    if words[:2] == ["relnet", "run"] and flag == "--duration" and words[2] in EXPERIMENTS:
        return f"{EXPERIMENTS[words[2]].duration_s:g}"
    if where == "relnet bench" and flag == "--duration":
        return f"{BENCH_DURATION_S:g}"
    if where.startswith("experiments/") and flag in ("--trials", "--chips"):
        return _script_parse_default(ROOT / where, flag[2:])
    return None


def _script_parse_default(script, name):
    """What ``script`` passes to ``parse(..., name=...)``, or parse's own default."""
    import inspect
    sys.path.insert(0, str(ROOT / "experiments"))
    try:
        from _common import parse
    finally:
        sys.path.remove(str(ROOT / "experiments"))
    value = inspect.signature(parse).parameters[name].default
    for node in ast.walk(ast.parse(script.read_text())):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "parse":
            value = next((ast.literal_eval(k.value) for k in node.keywords
                          if k.arg == name), value)
    return None if value is None else str(value)


def _other_meaning(flag, where):
    """A declared flag that means something else in an entry point: the file an export
    writes, the folder a figure goes to (not the results folder), the bench's measure of
    real time (not a run paced by it) and of a plant's cost (not the plant a run drives:
    without it the bench measures no plant)."""
    return ((flag == "--out" and (where in ("relnet export-config", "relnet export-netlist")
                                  or where.startswith("figures/")))
            or (flag in ("--realtime", "--plant") and where == "relnet bench"))


def _declarations():
    """``{flag: [Param, ...]}`` of every declared parameter of every settings class."""
    from relnet.control.schedules import Sine
    from relnet.network.calibration_record import CalibrationSettings
    from relnet.study.sweep import SweepOptions
    flags = {}
    for cls in (LoopSettings, OpenLoopSettings, Step, Sine, CalibrationSettings,
                SweepOptions):
        for _, p, default in declared(cls):
            flags.setdefault(p.flag, []).append((p, default))
    return flags


def _helped_options(text):
    """``{flag: its help, whitespace folded}`` from an argparse ``--help`` text."""
    options, flag = {}, None
    for line in text.split("options:", 1)[-1].splitlines():
        found = re.match(r"\s{2}(--[\w-]+)(.*)", line)
        if found:
            flag, rest = found.groups()
            # after the flag: its metavar and aliases, then (two spaces on) its help
            options[flag] = rest if re.match(r"\s{2}", rest) else (
                re.split(r"\s{2,}", rest, maxsplit=1) + [""])[1]
        elif flag and line.startswith(" " * 6):
            options[flag] += " " + line
    return {f: " ".join(h.split()) for f, h in options.items()}


def _entry_points_help():
    """``{entry point: --help text}`` of every relnet command and every script."""
    helps = {}

    def walk(parser, name):
        subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
        if not subs:
            helps[name] = parser.format_help()
        for sub in subs:
            for child, p in sub.choices.items():
                walk(p, f"{name} {child}")
    walk(build_parser(), "relnet")
    scripts = sorted(ROOT.glob("experiments/[!_]*.py")) + sorted(
        p for p in ROOT.glob("figures/*.py") if p.name != "make_figure.py")
    for script in scripts:
        helps[str(script.relative_to(ROOT))] = _script_help(script)
    return helps


def _script_help(script: Path) -> str:
    """``python SCRIPT --help``'s text, run in this process (as a script, beside its
    folder's helpers, with its own ``sys.argv``): importing the simulator once rather
    than once per script."""
    out = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(out):
        mp.setattr(sys, "argv", [str(script), "--help"])
        mp.syspath_prepend(str(script.parent))
        with pytest.raises(SystemExit) as done:
            runpy.run_path(str(script), run_name="__main__")
    assert done.value.code in (0, None), (script, done.value.code)
    return out.getvalue()


@pytest.mark.slow
def test_every_entry_point_takes_a_declared_parameter_from_its_declaration():
    """Every relnet command and every script under experiments/ and figures/: an option
    with a declared parameter's flag says the declaration's help and its default (or
    one of :data:`OWN_DEFAULTS`), so no entry point writes a default again."""
    declarations = _declarations()
    checked = 0
    for where, text in _entry_points_help().items():
        for flag, helped in _helped_options(text).items():
            if flag not in declarations or _other_meaning(flag, where):
                continue
            checked += 1
            ours = [(p, d) for p, d in declarations[flag] if helped.startswith(
                " ".join(p.help.split()).split(" (")[0])]
            assert ours, f"{where} {flag}: not the declared option ({helped!r})"
            said = re.findall(r"\(default ([^\s)]+)", helped)
            if not said or p_kind_is_bool(ours) or all(d is None for _, d in ours):
                continue           # a default that depends on another option says so
            shown = said[-1]
            declared_defaults = {_shown(p, d) for p, d in ours}
            own = _own_default(where, flag)
            if own is not None:            # set by the entry point, from its one place
                assert shown == own, f"{where} {flag}: default {shown}, its own {own}"
            else:
                assert shown in declared_defaults or shown == OWN_DEFAULTS.get(flag), \
                    f"{where} {flag}: default {shown}, declared {declared_defaults}"
    assert checked > 60


def p_kind_is_bool(ours):
    return all(p.kind is bool for p, _ in ours)


def _shown(p, default):
    if p.kind is tuple:
        return ",".join(default)
    return f"{default:g}" if isinstance(default, float) else str(default)


def test_settings_are_frozen_values_that_carry_only_their_fields(monkeypatch):
    """Making settings probes no compiler and hides nothing: what a run reads is in
    its fields, which ``dataclasses.replace`` copies; resolving is a step that returns
    new settings (the ``auto`` engine, the gains), the given ones unchanged."""
    import dataclasses

    def probe():
        raise AssertionError("a compiler was probed while settings were made")

    monkeypatch.setattr("relnet.control.settings.compiler_works", probe)
    settings = LoopSettings(engine="auto", controller="pi", profile="ideal")
    with pytest.raises(dataclasses.FrozenInstanceError):
        settings.kp = 50.0
    settings.chip(), settings.to_json()
    assert set(vars(settings)) == {f.name for f in dataclasses.fields(settings)}
    monkeypatch.setattr("relnet.control.settings.compiler_works", lambda: True)
    resolved = settings.resolved()
    assert (resolved.engine, resolved.control.ki, resolved.control.kd) == (
        "standalone", TERM_GAINS["spiking"]["ki"], 0.0)
    assert (settings.engine, settings.control.ki) == ("auto", None)
    assert resolved.resolved() == resolved
    assert dataclasses.replace(resolved, kp=50.0).engine == "standalone"


def test_each_default_is_declared_once_and_its_users_read_it():
    """The defaults once written twice: the pointers' weight, the pulse width of Kp 100,
    the served plant's address, the head environment's id, bench's help."""
    from relnet.control.pacing import PACED_S
    from relnet.control.plant import SERVED_ADDRESS
    from relnet.pfm.motor import MATCHED_GAINS, DCMotor
    from relnet.pfm.pointers import POINTER_PARAMETERS, POINTER_WEIGHT_PA
    from relnet.pfm.settings import PFMSettings
    from relnet.plants.gym_plant import ENV_ID, Gym
    from relnet.plants.remote import Remote
    assert PFMSettings().pointer_weight_pa == POINTER_WEIGHT_PA
    assert POINTER_PARAMETERS["Iw_fast_exc"] == f"{POINTER_WEIGHT_PA:g} pA"
    assert DCMotor().pulse_ms == dict(MATCHED_GAINS)[100.0]
    serve = build_parser().parse_args(["plant", "serve"])
    assert serve.bind == Remote().address == SERVED_ADDRESS
    assert Gym().address == ENV_ID
    text = " ".join(build_parser()._subparsers._group_actions[0].choices["bench"]
                    .format_help().split())
    assert f"with --realtime, of the paced step: {PACED_S:g} s" in text


def test_bench_realtime_takes_dt_and_refuses_what_it_does_not_use(monkeypatch, capsys):
    """``relnet bench --realtime`` runs the paced step at ``--dt``; ``--repeat`` (of the
    other measurements) is refused, naming it, not ignored."""
    from relnet.cli.main import main
    from relnet.plants import bench
    got = []
    monkeypatch.setattr(bench, "run", lambda args: got.append(args.dt_ms) or 0)
    assert main(["bench", "--realtime", "--dt", "0.05"]) == 0 and got == [0.05]
    assert main(["bench", "--realtime", "--repeat", "2"]) == 2
    assert "give it without --repeat" in capsys.readouterr().err

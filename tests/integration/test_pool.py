"""Loaded models kept and reset for the next drop (coupling/pool.py): a drop taken from the pool flies as one loaded
anew, to the last bit, whatever drops came before it."""

import math
import tempfile
from pathlib import Path

import pytest
from jsbchute.coupling.drop import Drop
from jsbchute.coupling.pool import ModelPool
from jsbchute.mission.carp import find_carp, run_sample
from jsbchute.mission.scenario import load_scenario
from jsbchute.mission.spec import DropSpec, SampledInputs

from tests.builders import GRAVITY_FREE_PLANET, edit_once, root_copy, write_run_script

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))
#: Samples flown of each example, pooled and each loaded anew.
SAMPLES = 3


def _same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))


@pytest.mark.jsbsim
@pytest.mark.slow
@pytest.mark.parametrize("example", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_pooled_samples_are_those_of_models_loaded_anew(example, tmp_path):
    """The five examples: a static line's chain, a drogue cut away over a main (its mass shed), a cluster, a
    sounding's air (its temperature bias and sea-level pressure written), a stick, turbulence: every column of
    every sample's rows equal, the later samples flown on the model the earlier ones left."""
    scenario = load_scenario(example)
    carp = find_carp(scenario)
    with ModelPool() as pool:
        pooled = [run_sample(scenario, carp, 7, index, tmp_path / "pooled", pool) for index in range(SAMPLES)]
        loads = pool.loads
    anew = [run_sample(scenario, carp, 7, index, tmp_path / "anew") for index in range(SAMPLES)]
    assert loads == 1
    for index, (rows, expected) in enumerate(zip(pooled, anew)):
        for row, want in zip(rows, expected, strict=True):
            differ = {key: (row[key], want[key]) for key in want if not _same(row[key], want[key])}
            assert not differ, f"{example.name} sample {index} load {want['load']}: pooled != anew: {differ}"


@pytest.mark.jsbsim
def test_a_reset_model_starts_in_the_state_of_a_new_one(tmp_path):
    """After a drop of a22-halo (its drogue cut away, the main open, the wind written), the next drop's model,
    reset, holds every property as a new one does once its initial conditions are run, but JSBSim's frame count."""
    scenario = load_scenario(ROOT / "examples" / "a22-halo-drogue-main.toml")
    nominal = DropSpec.from_scenario(scenario)
    sample = SampledInputs.draw(scenario, 7, 1, 0).applied_to(nominal.released_at(35.0, -79.0), scenario.wind,
                                                               scenario.knot_fps)
    with ModelPool() as pool:
        nominal.fly(tmp_path / "first", every_step=False, pool=pool)
        pooled, _ = sample.drop(tmp_path / "second", pool=pool)._load()
        fresh_drop = sample.drop(tmp_path / "third")
        # Drop.run makes the folder of a new model's own outputs.
        fresh_drop._outputs = tempfile.TemporaryDirectory()
        fresh, _ = fresh_drop._load()
        names = [line.split(" ")[0] for line in fresh.get_property_catalog()]
        assert names == [line.split(" ")[0] for line in pooled.get_property_catalog()]
        differ = {name: (pooled[name], fresh[name]) for name in names
                  if name != "simulation/frame" and not _same(pooled[name], fresh[name])}
        fresh_drop._outputs.cleanup()
    assert not differ, f"a reset model differs from a new one in {len(differ)} properties: {differ}"


@pytest.mark.jsbsim
def test_drops_the_pool_cannot_reset_exactly_are_loaded_anew(tmp_path):
    """A planet's (the pool's initial position is the Earth's) and turbulence without a seed (JSBSim's winds would
    draw from the generator the last drop left): flown, never kept."""
    planet = tmp_path / "planet.xml"
    planet.write_text(GRAVITY_FREE_PLANET)
    with ModelPool() as pool:
        for _ in range(2):
            Drop.from_options("flat28-200lb", 13000.0, 300.0, planet=planet, pool=pool).run(
                stop_after_inflation=True, every_step=False)
        rough = {"atmosphere/turb-type": 3.0, "atmosphere/turbulence/milspec/severity": 3.0,
                 "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps": 30.0}
        for _ in range(2):
            Drop.from_options("flat28-200lb", 13000.0, 300.0, properties=rough, pool=pool).run(
                stop_after_inflation=True, every_step=False)
        assert pool.loads == 0


def _opened(pool=None, **options):
    """A flat28-200lb drop from 13,000 ft to its full inflation: its summary but for its script's path."""
    summary = Drop.from_options("flat28-200lb", 13000.0, 300.0, pool=pool, **options).run(
        stop_after_inflation=True, every_step=False).summary
    return {key: value for key, value in vars(summary).items() if key != "script"}


@pytest.mark.jsbsim
def test_drops_setting_other_properties_take_other_models(tmp_path):
    """A property one drop creates (a cluster's count) would stay in the model for the next, which jsbchute would
    read as a cluster: the names of a drop's properties are part of the pool's key."""
    with ModelPool() as pool:
        _opened(pool, properties={"parachute/cluster-count": 2.0})
        second = _opened(pool)
        assert pool.loads == 2
    assert second == _opened()


@pytest.mark.jsbsim
def test_state_a_reset_keeps_is_not_pooled(tmp_path):
    """Culp's turbulence (its state outlives JSBSim's reset), a model's function drawing random numbers (its own
    generator is not seeded again) and a user's run script (its initialization may leave out what the last one
    set): each drop loaded anew, as if without a pool."""
    culp = {"atmosphere/turb-type": 2.0, "atmosphere/turb-gain": 0.5, "atmosphere/turb-rate": 1.0,
            "atmosphere/randomseed": 5.0}
    root = root_copy(tmp_path / "root")
    edit_once(root / "aircraft" / "load-common" / "aerodynamics.xml", "<property>aero/payload-cd</property>\n",
              '<sum><property>aero/payload-cd</property><urandom seed="3" lower="0" upper="0.2"/></sum>\n')
    script = write_run_script(tmp_path / "user.xml", "flat28-200lb", initialize="release-13000ft-250fps", events=[
        ("deploy", "simulation/sim-time-sec ge 1.0", {"parachute/deploy-cmd": 1})])
    with ModelPool() as pool:
        culp_drops = [_opened(pool, properties=culp) for _ in range(2)]
        random_drops = [_opened(pool, root=root) for _ in range(2)]
        for _ in range(2):
            Drop(script, pool=pool).run(stop_after_inflation=True, every_step=False)
        assert pool.loads == 0
    assert culp_drops[1] == _opened(properties=culp) and random_drops[1] == _opened(root=root)

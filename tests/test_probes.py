"""The stop line's saturation flow measured in SUMO (`measure_saturation_flow`)."""

import pytest

from tuner.errors import InputError
from tuner.simulation.probes import measure_saturation_flow
from tuner.site.intersection import load_intersection

pytestmark = pytest.mark.sumo


def test_hcm_saturation_flow_between_1800_and_2000():
    flow = measure_saturation_flow(load_intersection("hcm"))
    assert 1800 <= flow <= 2000


def test_too_few_crossings_for_the_saturation_flow_is_a_clear_error():
    # 350 s at 1,500 veh/h cannot bring 1,000 vehicles to the stop line
    with pytest.raises(InputError, match="only [0-9]+ vehicles crossed .* needs 1000"):
        measure_saturation_flow(load_intersection("hcm"), seeds=range(1), last=1000)


def test_calibrated_intersection_gives_the_saturation_flow_it_records():
    calibrated = load_intersection("calibrated")
    provenance = calibrated.calibration
    first, last = provenance["heldout_seeds"]
    flow = measure_saturation_flow(calibrated, seeds=range(first, last + 1))
    assert flow == pytest.approx(provenance["saturation_flow_veh_h"], abs=0.05)
    assert flow > 2300  # the paper's VISSIM intersection discharges at about 2,400 veh/h or more

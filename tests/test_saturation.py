"""The saturation flow: the calibration's record, else measured once and cached."""

from tuner.simulation import network, probes
from tuner.simulation.saturation import saturation_flow


def test_the_calibrations_value_for_the_same_sumo_else_measured_once(
    intersection, monkeypatch, tmp_path
):
    """The calibrated intersection records 2,491.3 veh/h measured by SUMO 1.28.0:
    used as is under that version; under another, measured once and cached."""
    monkeypatch.setenv("TUNER_CACHE_DIR", str(tmp_path))
    assert intersection.calibration["saturation_flow_veh_h"] == 2491.3
    measured = []

    def measure(site, seeds):
        measured.append(tuple(seeds))
        return 1834.56

    monkeypatch.setattr(probes, "measure_saturation_flow", measure)
    version = intersection.calibration["sumo"]
    monkeypatch.setattr(network, "sumo_version", lambda: version)
    assert saturation_flow(intersection) == {
        "veh_h": 2491.3,
        "source": "calibration",
        "sumo": version,
    }
    assert measured == []
    monkeypatch.setattr(network, "sumo_version", lambda: "Eclipse SUMO sumo 9.9.9")
    assert saturation_flow(intersection) == {
        "veh_h": 1834.6,
        "source": "simulated",
        "sumo": "Eclipse SUMO sumo 9.9.9",
        "seeds": list(range(10)),
    }
    assert measured == [tuple(range(10))]
    assert saturation_flow(intersection)["veh_h"] == 1834.6  # from the cache
    assert measured == [tuple(range(10))]

"""Digests of what a fixed set of evaluations decided and measured, bit for bit.

Each line: a run (the paper's site, RESCO's one-light and multi-light maps, the
four-leg example), then a SHA-256 of its raw record (every green's phase, start,
end, max green, max-out and end-of-red queue; every queue sample; every trip) and
of its measures (`Evaluation.to_dict`). Run it before and after a change to the
simulation loop or a controller: equal digests mean equal decisions and measures.

    python benchmarks/decision_digests.py > digests.txt
"""

import hashlib
import json
import pickle

from tuner.simulation import evaluation, loop
from tuner.simulation.estimators import QueueSource
from tuner.simulation.sites import load_site
from tuner.site.demand import Demand
from tuner.site.profile import load_profile

# (site, profile, arrivals, major and minor scale, controller, params, seed, queue source)
PAPER = "calibrated"
RUNS = [
    (PAPER, "profile1", "random", 1.0, 1.0, "typical", {"gmax1": 75, "gmax2": 15}, 3, None),
    (PAPER, "profile1", "platoon", 1.0, 1.0, "typical", {"gmax1": 75, "gmax2": 15}, 3, None),
    (PAPER, "profile2", "random", 1.2, 0.8, "typical", {"gmax1": 40, "gmax2": 10}, 4, None),
    (PAPER, "profile1", "random", 1.0, 1.0, "ql", {"beta": 2, "lb1": 40, "lb2": 10}, 4, None),
    (PAPER, "profile1", "platoon", 1.0, 1.0, "ql", {"beta": 2, "lb1": 40, "lb2": 10}, 4, None),
    (PAPER, "profile3", "random", 0.8, 1.2, "ql", {"beta": 3.5, "lb1": 20, "lb2": 8}, 5, None),
    *[
        (
            PAPER,
            "profile1",
            "random",
            1.0,
            1.0,
            "ql",
            {"beta": 2, "lb1": 40, "lb2": 10},
            10,
            (estimator, 0.4),
        )
        for estimator in ("est1", "est2", "est3")
    ],
    (
        PAPER,
        "profile3",
        "random",
        1.0,
        1.0,
        "dynamic-max",
        {"gmax1": 60, "gmax2": 20, "limit1": 90, "limit2": 30, "step": 2},
        5,
        None,
    ),
    (
        PAPER,
        "profile2",
        "random",
        1.0,
        1.0,
        "max-pressure",
        {"interval_s": 5, "margin_veh": 2},
        6,
        None,
    ),
    (
        PAPER,
        "profile2",
        "platoon",
        1.0,
        1.0,
        "max-pressure",
        {"interval_s": 3, "margin_veh": 0},
        6,
        None,
    ),
    (PAPER, "profile1", "random", 1.0, 1.0, "sotl", {"theta": 28, "omega": 26, "mu": 7}, 7, None),
    (PAPER, "profile1", "random", 1.0, 1.0, "webster", {}, 8, None),
    (PAPER, "profile1", "random", 1.0, 1.0, "fixed", {"green1_s": 40, "green2_s": 20}, 8, None),
    (
        PAPER,
        "profile1",
        "random",
        1.0,
        1.0,
        "sumo-actuated",
        {"gmax1": 75, "gmax2": 15, "max_gap_s": 3, "detector_gap_s": 2, "passing_time_s": 2},
        9,
        None,
    ),
    (
        PAPER,
        "profile1",
        "platoon",
        1.0,
        1.0,
        "sumo-delay-based",
        {"gmax1": 75, "gmax2": 15, "detector_range_m": 100, "min_time_loss_s": 1},
        9,
        None,
    ),
    ("cologne1", None, None, 1.0, 1.0, "fixed", {}, 2, None),
    (
        "cologne1",
        None,
        None,
        1.0,
        1.0,
        "typical",
        {"gmax1": 30, "gmax2": 8, "gmax3": 30, "gmax4": 8},
        2,
        None,
    ),
    (
        "cologne1",
        None,
        None,
        1.0,
        1.0,
        "ql",
        {"beta": 2, "lb1": 20, "lb2": 6, "lb3": 20, "lb4": 6},
        2,
        None,
    ),
    ("cologne1", None, None, 1.0, 1.0, "max-pressure", {"interval_s": 5, "margin_veh": 1}, 2, None),
    ("cologne1", None, None, 1.0, 1.0, "sotl", {"theta": 40, "omega": 30, "mu": 3}, 2, None),
    (
        "ingolstadt1",
        None,
        None,
        1.0,
        1.0,
        "sumo-actuated",
        {
            "gmax1": 40,
            "gmax2": 30,
            "gmax3": 40,
            "max_gap_s": 3,
            "detector_gap_s": 2,
            "passing_time_s": 2,
        },
        2,
        None,
    ),
    (
        "main-and-5th",
        None,
        None,
        1.0,
        1.0,
        "typical",
        {"gmax1": 12, "gmax2": 36, "gmax3": 8, "gmax4": 24},
        1,
        None,
    ),
    # sites of several lights: every light its own controller
    ("cologne8", None, None, 1.0, 1.0, "typical", {"gmax_scale": 1.2}, 1, None),
    ("grid4x4", None, None, 1.0, 1.0, "max-pressure", {"interval_s": 5, "margin_veh": 1}, 1, None),
]


def main() -> None:
    raws = []
    for wrapped in ("run", "run_sumo_program"):
        original = getattr(loop, wrapped)

        def capture(*args, _original=original, **kwargs):
            raws.append(_original(*args, **kwargs))
            return raws[-1]

        setattr(loop, wrapped, capture)
    for site_name, profile, arrivals, major, minor, controller, params, seed, cv in RUNS:
        site = load_site(site_name)
        demand = (
            None
            if profile is None
            else Demand(
                load_profile(profile), arrivals=arrivals, major_scale=major, minor_scale=minor
            )
        )
        source = evaluation.TRUE_QUEUES if cv is None else QueueSource(*cv)
        result = evaluation.evaluate(site, demand, controller, params, seed, source)
        raw = raws.pop()
        raw_digest = hashlib.sha256(
            pickle.dumps(
                (
                    raw.all_greens,
                    {k: v.tobytes() for k, v in raw.queue_m.items()},
                    raw.served,
                    raw.trips,
                    {k: v.tobytes() for k, v in raw.approach_queue_m.items()},
                )
            )
        ).hexdigest()
        measures = hashlib.sha256(
            json.dumps(result.to_dict(), sort_keys=True, default=str).encode()
        ).hexdigest()
        print(
            f"{site_name} {profile or ''} {arrivals or ''} {major:g}/{minor:g} {controller} "
            f"{json.dumps(params)} seed {seed} {cv or 'true'}: greens {len(raw.all_greens)} "
            f"delay {result.overall.delay_s:.4f} raw {raw_digest[:16]} measures {measures[:16]}",
            flush=True,
        )


if __name__ == "__main__":
    main()

"""The measures' definitions on hand-made inputs."""

import dataclasses

import numpy as np
import pytest

from tuner.controllers.base import GreenRecord
from tuner.simulation.measures import (
    ApproachMeasures,
    Cycle,
    CycleGreen,
    QueueMeasures,
    StreetMeasures,
    Trip,
    approach_measures,
    cycles,
    movement_measures,
    overall_measures,
    queue_length_m,
    queue_measures,
    street_measures,
    time_series,
    vehicle_delay_s,
    vehicle_stops,
)

LANE_M, CAR_M, QUEUE_SPEED, GAP_M = 500.0, 5.0, 10 / 3.6, 20.0


def queue(vehicles, queued_total=None):
    """vehicles: [(front position m, speed m/s)] from the stop line back."""
    table = dict(enumerate(vehicles))
    return queue_length_m(
        list(table),
        lambda v: table[v][0],
        lambda v: table[v][1],
        LANE_M,
        lambda v: CAR_M,
        QUEUE_SPEED,
        GAP_M,
        queued_total,
    )


def test_standing_queue_from_the_stop_line():
    # three cars standing, fronts at 495, 488, 481: the last rear is at 476 -> 24 m
    assert queue([(495, 0), (488, 0), (481, 0)]) == pytest.approx(24.0)


def test_discharging_front_keeps_the_line_connected():
    # the first car has left the queue (8 m/s > 10 km/h) but is 2 m from the stop line;
    # the two behind still wait: rear of the last at 483 - 5 = 478 -> 22 m
    assert queue([(498, 8.0), (490, 0.5), (483, 0.0)]) == pytest.approx(22.0)


def test_slow_vehicle_cut_off_upstream_is_not_queue():
    # a waiting car at the stop line, then a 30 m gap: the slow car behind is cut off
    assert queue([(495, 0), (460, 1.0)]) == pytest.approx(10.0)
    # no car within 20 m of the stop line: no queue at all
    assert queue([(470, 0), (463, 0)]) == 0.0
    assert queue([]) == 0.0


def test_moving_cars_at_the_back_do_not_extend_the_queue():
    # queue of two, then a car closing in at 12 m/s: the queue ends at the second
    assert queue([(495, 0), (488, 0), (475, 12.0)]) == pytest.approx(17.0)


def test_reading_stops_at_the_last_queued_vehicle():
    seen = []
    table = {0: (495, 0), 1: (488, 0), 2: (481, 0)}
    length = queue_length_m(
        [0, 1, 2],
        lambda v: seen.append(v) or table[v][0],
        lambda v: table[v][1],
        LANE_M,
        lambda v: CAR_M,
        QUEUE_SPEED,
        GAP_M,
        queued_total=2,
    )
    assert length == pytest.approx(17.0) and seen == [0, 1]


def test_the_boundaries_of_the_line_and_of_queued_belong_to_the_queue():
    # a car exactly 20 m (max gap) behind the stop line joins the line; one exactly at
    # 10 km/h is queued: its rear at 480 - 5 = 475 -> 25 m
    assert queue([(480, QUEUE_SPEED)]) == pytest.approx(25.0)
    # the same gap from the first car's rear (495 - 5 = 490 to 470): 30 m
    assert queue([(495, 0), (470, QUEUE_SPEED)]) == pytest.approx(35.0)


def test_each_vehicle_is_measured_by_its_own_length():
    # a 12 m bus standing first (front 495, rear 483) and a car 3 m behind it (front 480,
    # rear 475): 25 m; with the car's 5 m for both, the line would end 7 m nearer
    lengths = {"bus": 12.0, "car": 5.0}
    position = {"bus": 495.0, "car": 480.0}
    length = queue_length_m(
        ["bus", "car"], position.get, lambda v: 0.0, LANE_M, lengths.get, QUEUE_SPEED, GAP_M
    )
    assert length == pytest.approx(25.0)


def test_a_queue_of_one_vehicle_shorter_than_a_metre_is_measured_to_its_rear():
    # SUMO takes any vehicle length > 0: one 0.5 m long standing with its front 0.2 m
    # short of the stop line (499.8 m on the 500 m lane) is a queue of 0.2 + 0.5 = 0.7 m
    length = queue_length_m(
        ["v"], lambda v: 499.8, lambda v: 0.0, LANE_M, lambda v: 0.5, QUEUE_SPEED, GAP_M
    )
    assert length == pytest.approx(0.7)


def test_a_queue_s_mean_and_largest_over_its_samples():
    assert queue_measures(np.array([0.0, 6.0, 12.0, 2.0])) == QueueMeasures(5.0, 12.0)
    assert queue_measures(np.array([])) == QueueMeasures(0.0, 0.0)


def test_approach_and_movement_measures_by_the_vehicles_that_came_in_on_each():
    trips = [
        Trip("north", 0.0, 10.0, 1, "left"),
        Trip("north", 1.0, 20.0, 2, "through"),
        Trip("north", 2.0, 30.0, 0, "through"),
        Trip("east", 3.0, 4.0, 1, "right"),
        Trip("", 4.0, 99.0, 9),
    ]  # the last never reached the signal
    queues = {"north": np.array([0.0, 10.0]), "south": np.array([3.0, 3.0])}
    approaches = approach_measures(trips, queues)
    assert list(approaches) == ["east", "north", "south"]
    assert approaches["north"] == ApproachMeasures(20.0, 1.0, 3, 5.0, 10.0)
    assert approaches["east"] == ApproachMeasures(4.0, 1.0, 1, None, None)  # no lane sensed
    assert approaches["south"] == ApproachMeasures(0.0, 0.0, 0, 3.0, 3.0)  # nobody came
    movements = movement_measures(trips)
    assert list(movements) == ["east", "north"]
    assert movements["north"] == {
        "left": ApproachMeasures(10.0, 1.0, 1),
        "through": ApproachMeasures(25.0, 1.0, 2),
    }
    assert movements["east"] == {"right": ApproachMeasures(4.0, 1.0, 1)}


def test_vehicle_delay_and_stops():
    # 20 s lost driving + 5 s waiting to enter, 3 s of it lost before the approach
    assert vehicle_delay_s(20.0, 5.0, 3.0) == 22.0
    assert vehicle_delay_s(1.0, 0.0, 2.0) == 0.0  # never negative
    assert vehicle_stops(3, 1) == 2 and vehicle_stops(0, 0) == 0


def green(phase, start, end, max_green=20.0, max_out=False):
    return GreenRecord(phase, start, end, max_green, max_out, 4.0)


def test_cycles_and_max_outs():
    greens = [
        green(0, 0, 30),
        green(1, 33, 48, 15, True),
        green(0, 51, 71),
        green(1, 74, 79),
        green(0, 82, 100),
    ]
    rows = cycles(greens, end_s=100.0)
    assert [(r.start_s, r.length_s) for r in rows] == [(0, 51.0), (51, 31.0), (82, 18.0)]
    assert [r.complete for r in rows] == [True, True, False]
    assert [g.phase for g in rows[0].greens] == ["major", "minor"]
    assert rows[0].green("major").green_s == 30 and rows[0].green("minor").green_s == 15
    assert rows[0].green("minor").max_green_s == 15
    assert rows[0].green("minor").queue_at_red_end_veh == 4.0
    assert rows[0].green("minor").max_out and not rows[1].green("minor").max_out
    assert rows[2].green("minor") == CycleGreen("minor", 0.0, None, False, None)
    assert Cycle.from_dict(dataclasses.asdict(rows[0])) == rows[0]
    trips = [Trip("minor", 10.0, 30.0, 1), Trip("minor", 20.0, 10.0, 0)]
    m = street_measures(trips, np.array([0.0, 10.0, 20.0]), 2, greens, phase=1)
    assert (m.delay_s, m.stops, m.queue_m, m.max_queue_m, m.max_outs) == (20.0, 0.5, 10.0, 20.0, 1)


def test_street_measures_count_trips_and_served_and_an_empty_street_is_zero():
    trips = [Trip("major", 0.0, 4.0, 1), Trip("major", 5.0, 8.0, 3), Trip("major", 9.0, 0.0, 2)]
    greens = [green(0, 0, 30, max_out=True), green(1, 33, 48, max_out=True), green(0, 51, 71)]
    m = street_measures(trips, np.array([0.0, 6.0, 12.0]), 2, greens, phase=0)
    assert m == StreetMeasures(
        delay_s=4.0, stops=2.0, queue_m=6.0, max_queue_m=12.0, vehicles=3, served=2, max_outs=1
    )
    empty = street_measures([], np.array([]), 0, [], phase=1)
    assert empty == StreetMeasures(0.0, 0.0, 0.0, 0.0, 0, 0, 0)


def test_overall_measures_weigh_delay_by_vehicle_and_average_the_queues():
    streets = {
        "major": StreetMeasures(9.0, 1.0, 20.0, 50.0, vehicles=3, served=2, max_outs=1),
        "minor": StreetMeasures(33.0, 1.0, 10.0, 30.0, vehicles=1, served=1, max_outs=2),
    }
    trips = [
        Trip("major", 0.0, 6.0, 1),
        Trip("major", 1.0, 9.0, 1),
        Trip("major", 2.0, 12.0, 2),
        Trip("minor", 3.0, 33.0, 0),
    ]
    greens = [
        green(0, 0, 30, max_out=True),
        green(1, 33, 48, max_out=True),
        green(0, 51, 71),
        green(1, 74, 89, max_out=True),
    ]
    # delay (6 + 9 + 12 + 33) / 4 = 15 per vehicle, not the streets' mean 21
    assert overall_measures(streets, trips, greens) == StreetMeasures(
        delay_s=15.0, stops=1.0, queue_m=15.0, max_queue_m=50.0, vehicles=4, served=3, max_outs=3
    )


def test_with_no_street_measured_no_queue_is_and_served_counts_the_arrived_vehicles():
    trips = [Trip("", 0.0, 6.0, 1), Trip("", 1.0, 12.0, 2), Trip("", 2.0, 30.0, 0, arrived=False)]
    greens = [green(0, 0, 30, max_out=True), green(2, 33, 48), green(3, 51, 60, max_out=True)]
    assert overall_measures({}, trips, greens) == StreetMeasures(
        delay_s=16.0,
        stops=1.0,
        queue_m=None,
        max_queue_m=None,
        vehicles=3,
        served=2,
        max_outs=2,
    )


def test_time_series_bins_by_desired_arrival():
    trips = [
        Trip("major", 10.0, 4.0, 1),
        Trip("major", 299.0, 8.0, 0),
        Trip("major", 300.0, 30.0, 2),
    ]
    queue_m = {"major": np.array([1.0] * 300 + [3.0] * 300), "minor": np.zeros(600)}
    rows = [r for r in time_series(trips, queue_m, 1.0, 600.0) if r.street == "major"]
    assert [(r.begin_s, r.vehicles, r.delay_s, r.stops) for r in rows] == [
        (0.0, 2, 6.0, 0.5),
        (300.0, 1, 30.0, 2.0),
    ]
    assert [r.queue_m for r in rows] == [1.0, 3.0]


def test_time_series_bins_end_at_their_last_sample_whatever_the_sample_interval():
    # a sample every 2 s, the k-th (from 0) at 2 (k + 1) s: bin 0 holds those at 2..300 s;
    # only the one at 300 s is not zero, so bin 0 averages 150 / 150 = 1 m and bin 1 0 m
    samples = np.zeros(300)
    samples[149] = 150.0
    queue_m = {"major": samples, "minor": np.zeros(300)}
    rows = [r for r in time_series([], queue_m, 2.0, 600.0) if r.street == "major"]
    assert [(r.begin_s, r.queue_m) for r in rows] == [(0.0, 1.0), (300.0, 0.0)]

<?xml version="1.0" encoding="UTF-8"?>
<!-- Traffic for the oncoming scenario on two_lane_road (docs/scenarios.md): a stream of cars on
     west_to_east, the lane opposite the ego's (automatic placement puts the ego on east_to_west_0),
     on average one every 8 s (450 vehicles/hour) from 0 s to 1 h, each second a car with probability
     1/8: SUMO's random number generator, seeded with the run's seed, decides the departures, so the
     seeds differ in the gaps of the stream, not only in speedDev; nothing in the ego's own direction,
     where cars would queue behind the parked obstacle on a road without overtaking.
     Used as the traffic file of run_scenario.py with the oncoming scenario (docs/scenarios.md has the command). -->
<routes>
    <vType id="car" vClass="passenger" speedDev="0.1"/>
    <route id="eastbound" edges="west_to_east"/>
    <flow id="oncoming" type="car" route="eastbound" begin="0" end="3600" probability="0.125" departLane="best"
          departSpeed="max"/>
</routes>

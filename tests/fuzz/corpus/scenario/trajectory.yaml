# Apophis 2029: Earth's track relative to the asteroid over the 6 h window around perigee.
# Run:   scripts/tidesurf run scenarios/apophis_2029_trajectory.yaml
# Writes out/apophis_2029_trajectory/trajectory.csv (t_s = seconds from perigee) and manifest.json.
scenario:
  name: apophis_2029_trajectory
  description: Two-body hyperbola of the 13 April 2029 flyby (JPL close-approach data, solution 220).

time:
  epoch: 2029-04-13T21:46:12.746 TDB   # t = 0 at perigee
  start: -3 h
  stop: 3 h
  sync: 60 s

components:
  earth:
    type: ephemeris.hyperbola
    perigee_radius: 38011.5 km       # 5.96 R_earth
    v_inf: 5.8414 km/s
    perigee_epoch: 2029-04-13T21:46:12.746 TDB   # JD 2462240.407091969 TDB (JPL prints 21:46:12.7)

  trajectory:
    type: output.csv
    file: trajectory.csv
    channels: [earth.position, earth.velocity, earth.distance]

outputs: [trajectory]

--set components.earth.perigee_radius=1 km
--set components.earth.v_inf=400000 km/s
time: {start: -1 h, stop: 1 h, sync: 600 s}
components:
  earth: {type: ephemeris.hyperbola}
  out: {type: output.csv, channels: [earth.distance]}

--set time.stop=1e18 h
--set time.sync=1e-9 s
time: {start: -1 h, stop: 1 h, sync: 600 s}
components:
  earth: {type: ephemeris.hyperbola}
  out: {type: output.csv, channels: [earth.distance]}

--set run.threads=100000
time: {start: -1 h, stop: 1 h, sync: 600 s}
components:
  earth: {type: ephemeris.hyperbola}
  out: {type: output.csv, channels: [earth.distance]}

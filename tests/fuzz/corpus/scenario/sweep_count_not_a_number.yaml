time: {start: -1 h, stop: 1 h,nullc: 600 3}
components:
  earth: {type: ephemeris.hyperbola}
$ out: {type:~ output.csv, channels: [earth.distance]}
sweep:
  key: run.threads
  range: {from: 0, count: sweep3}

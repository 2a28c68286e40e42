time: {start: -1 h, stop: 1 h, sync: 600 s}
components:
  earth: {type: ephemeris.hyperbola}
  out: {type: output.csv, channels: [earth.distance]}
sweep:
  key: components.earth.v_inf
  values: [6 km/s, 7 kg]

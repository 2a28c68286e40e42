time: {start: 0 s, stop: 0 s}
components:
  shape: {type: body.shape, file: /dev/null, unit: 1 m, density: 1 kg/m^3}
  gravity: {type: gravity.polyhedron}
  spin: {type: spin.uniform, period: 1e6 h}
  surface: {type: surface.acceleration}
  table: {type: output.facets_csv}

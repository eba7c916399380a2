# Coverage study for the study key reference (docs/src/study-keys.md): the keys the built-in
# studies leave out (a zip of a list, a table and a range axis, an axis without a key, criteria:,
# case_timeout_s, a published figure's statistic and source). Never run: it is read only.
name: coverage_study_keys
description: keys the built-in studies do not use
scene: splash_drop
set:
  simulation.duration: 2
axes:
  - name: sea
    zip:
      - {name: hs, key: environment.waves.hs, values: [0.5, 1.0]}
      - name: ws
        columns: {speed: "", start: ""}
        rows: {A: [0.1, 10], B: [0.2, 20]}
      - {name: wind, range: {from: 5, to: 10, step: 5}}
  - {name: factor, range: {from: 1, to: 2, step: 1}}
derived:
  - {name: tp, key: environment.waves.tp, value: 6 + 2 * factor}
seeds: [1, 2]
criteria: false
case_timeout_s: 600
keep_timeseries: true
collect:
  top_z: channels.drop.z.max
tables:
  - {name: by_hs, metrics: [top_z], rows: hs, columns: factor, statistic: max}
plots:
  - {metric: top_z, x: factor, lines: hs, statistic: mean}
published:
  - {metric: top_z, cell: {hs: 0.5}, statistic: max, value: 1.0, source: "a made-up figure"}

# The PASS scene on the task plane z0 = 0.4452 m, DH base frame, metres. ASSUMED geometry: the
# truss stands and module of the paper are not published; these shapes only place obstacles where
# the paper's figures suggest them (a column around the base, two stands across the ±y sides, one
# module beside the start).
obstacles:
  - {type: disc, center: [0.0, 0.0], radius: 0.30}         # robot column and shoulder
  - {type: box, center: [0.0, -0.95], size: [0.6, 0.5]}    # truss stand
  - {type: box, center: [0.0, 1.05], size: [0.5, 0.4]}     # truss stand
  - {type: box, center: [-0.75, 0.75], size: [0.35, 0.35]} # truss module

# UR10e, manufacturer standard DH (docs/mathematics.md, "The UR10e / PASS experiment"); the same arm as the `ur10e` preset.
name: ur10e
convention: dh
joints:
  - {d: 0.1807, a: 0.0, alpha: 90, limits: [-180, 180]}
  - {d: 0.0, a: -0.6127, alpha: 0, limits: [-180, 180]}
  - {d: 0.0, a: -0.57155, alpha: 0, limits: [-180, 180]}
  - {d: 0.17415, a: 0.0, alpha: 90, limits: [-180, 180]}
  - {d: 0.11985, a: 0.0, alpha: -90, limits: [-180, 180]}
  - {d: 0.11655, a: 0.0, alpha: 0, limits: [-180, 180]}
tool: [0, 0, 0]

kind: density
name: small
robots: [planar-3]
reference_samples: 1000
seed: 3
methods:
  - gaussian
  - {name: batch, batches: [2]}
  - {name: em, components: [2], samples: [1e3]}
  - {name: histogram, cells: [4], samples: [1e3]}

kind: density
name: small
robots: [planar-3]
reference_samples: 1000
seed: 3
gaussian: true
batch: {batches: [2]}
em: {components: [2], samples: [1e3]}
histogram: {cells: [4], samples: [1e3]}

# Leaky dielectric drop in a uniform DC field (Taylor 1966): prolate, R = 3, Q = 1.
scene: drop
geometry: {n: 32}
field: {model: leaky_dielectric, ca: 0.1, sigma_r: 3.0, eps_r: 1.0}
dynamics: {t_end: 10.0}
output: {dir: runs/drop_leaky_dielectric, every: 1.0}

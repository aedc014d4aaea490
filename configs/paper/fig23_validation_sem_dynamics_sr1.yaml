# Das & Thaokar, Fig. 23a (appendix, deformation validation): DD(t) of a Skalak capsule at
# small Ca = 0.05 (also Ca = 0.01: --set field.ca=0.01) with BEM-SM (field.model: sem),
# sigma_r = 1, C_m = 50, G_m = 0, eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: SEM analytical theory, BEM-SM and BEM-CM agree closely.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: sem, ca: 0.05, sigma_r: 1.0, eps_r: 1.0, c_m: 50.0, g_m: 0.0}
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 1000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig23_validation_sem_dynamics_sr1, every: 10.0}

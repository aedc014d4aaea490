# Das & Thaokar, Fig. 3: DD(t) at Ca = 0.25, sigma_r = 10, Skalak (C = 1) membrane, BEM-CM
# (capacitor), C_m = 50, G_m = 0, eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: large intermediate prolate DD (t_MW < t < t_cap), then relaxation to the same prolate steady DD
# as the other sigma_r; Skalak and neo-Hookean nearly identical.
# Also Fig. 4 (shapes at t = 0, 12, 40, inf): ehdframe plot RUN --kind shapes.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.25, sigma_r: 10.0, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 2000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig3_dd_sr10_skalak, every: 4.0}

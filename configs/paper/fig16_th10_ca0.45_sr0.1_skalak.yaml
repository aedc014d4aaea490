# Das & Thaokar, Fig. 16 (t_H = 10 curve; the t_H = 1 curve is large_ca_0.45_sr0.1_skalak.yaml)
# and Fig. 17 a-d: Skalak capsule, t_H = 10, Ca = 0.45, sigma_r = 0.1, C_m = 50, G_m = 0,
# eps_r = 1, kappa_b = 0.001.
# Paper: much smaller intermediate deformation than with t_H = 1; no biconcave or hexagonal
# shapes, weaker squaring (shapes at t = 0, 105, 260, inf).
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 10.0}
field: {model: capacitor, ca: 0.45, sigma_r: 0.1, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 3000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig16_th10_ca0.45_sr0.1_skalak, every: 5.0}

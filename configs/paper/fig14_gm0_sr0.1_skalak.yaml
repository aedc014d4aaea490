# Das & Thaokar, Fig. 14 (membrane conductance): Skalak capsule, Ca = 0.25, sigma_r = 0.1,
# C_m = 50, G_m = 0 (curves G_m = 0, 1, 10), eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: the steady DD depends on G_m (drop-like as G_m -> inf); at sigma_r = 0.1 the steady
# state turns oblate for G_m = 1, 10 (always prolate for G_m = 0).
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.25, sigma_r: 0.1, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 2000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig14_gm0_sr0.1_skalak, every: 10.0}

# Das & Thaokar, Figs. 10 and 11: Skalak capsule, Ca = 2, sigma_r = 10, C_m = 50, G_m = 0,
# eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: no oblate shapes; large prolate deformation at t = 1, 4 (tensile traction), relaxing at
# t = 40, 70 to a prolate steady shape; T_s largest at the equator at short times.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 2.0, sigma_r: 10.0, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 1000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/large_ca_2_sr10_skalak, every: 1.0}

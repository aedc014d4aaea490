# Das & Thaokar, Fig. 21 (appendix, electric field validation): BEM-CM on a frozen unit
# sphere (dynamics.frozen_shape: true), sigma_r = 10, C_m = 50, G_m = 0, eps_r = 1, Ca = 0.25
# (the paper plots tau/Ca, so Ca only scales the tractions).
# Paper: phi_m, tau_n/Ca, tau_t/Ca vs t at theta = 0, pi/4, pi/2.5, pi/2 match the analytical
# electrostatic theory (AET).
# Plot: ehdframe plot RUN --kind fields (profiles vs theta at selected times).
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.25, sigma_r: 10.0, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 500.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7, frozen_shape: true}
output: {dir: runs/fig21_validation_field_frozen_sr10, every: 2.0}

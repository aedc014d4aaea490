# Vesicle in a DC field with the outer fluid more conducting (sigma_r = 0.1), capacitive
# membrane (SEM): before the membrane charges (t_cap = C_m (1/2 + 1/sigma_r) = 21) the field
# compresses the poles, as for a leaky-dielectric drop with sigma_r < 1: the prolate v = 0.95
# vesicle's poles flatten and dimple ("squaring": Riske & Dimova, Biophys. J. 88, 1143, 2005;
# Salipante & Vlahovska, Soft Matter 10, 3386, 2014), it turns oblate, and once charged it
# returns to the prolate steady state of prolate_sigma1.yaml (a prolate-oblate-prolate
# transition).  Ca = a^3 eps_e eps0 E0^2 / kappa, kappa = 1, t_h = 1.  Measured with this file
# (N = 32): oblate from t = 0.57 to 49.6, DD_min = -0.2385 at t = 0.73, final DD = 0.221422
# and tension -1.281 (prolate_sigma1.yaml: 0.221422, -1.282); area/volume excursions 1.9e-7,
# 1.0e-7 (during the flips).  N = 24 (tests/validation/test_vesicle.py): pole curvature < 0
# from t ~ 0.55, the same DD_min, back to prolate at t ~ 45 (the flip leaves an unstable oblate
# state, so its time depends on the resolution).
scene: vesicle
geometry: {n: 32, initial: spheroid, reduced_volume: 0.95}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: sem, ca: 10.0, sigma_r: 0.1, eps_r: 1.0, c_m: 2.0, g_m: 0.0}
dynamics: {t_end: 200.0, method: BDF, rtol: 1.0e-7, atol: 1.0e-10}
output: {dir: runs/vesicle_squaring_sigma0.1, every: 0.5}

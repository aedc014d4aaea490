# Vesicle in a DC field, equal conductivities (sigma_r = 1), capacitive membrane (SEM): the
# membrane charges (t_cap = C_m (1/2 + 1/sigma_r) = 3), the inner field is screened and the
# Maxwell stress of the outer field, -(Ca/2) E_t^2 at the charged membrane, pulls the
# v = 0.95 vesicle into a more elongated prolate shape than its rest shape (DC limit of
# Vlahovska, Gracia, Aranda-Espinoza & Dimova, Biophys. J. 96, 4789, 2009: prolate whatever
# sigma_r once charged).  Ca = a^3 eps_e eps0 E0^2 / kappa; bending modulus kappa = 1 (the scene's
# own Helfrich bending); t_h = (mu a^3/kappa)/t_e = 1.  Measured with this file (N = 32):
# DD 0.2253 (spheroid) -> 0.2208 (t = 0.29) -> 0.221422 at the charged steady state (rest shape
# 0.219828), tension -5.18 -> -1.282, area/volume excursions 1.9e-8, 2.2e-8.  The steady state does not depend on sigma_r or on the
# membrane model; squaring_sigma0.1.yaml is the same vesicle with sigma_r = 0.1.
scene: vesicle
geometry: {n: 32, initial: spheroid, reduced_volume: 0.95}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: sem, ca: 10.0, sigma_r: 1.0, eps_r: 1.0, c_m: 2.0, g_m: 0.0}
dynamics: {t_end: 200.0, method: BDF, rtol: 1.0e-7, atol: 1.0e-10}
output: {dir: runs/vesicle_prolate_sigma1, every: 1.0}

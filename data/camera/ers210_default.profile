# The ERS-210's camera as the simulator models it by default: the "full"
# preset with every value written out. Units in each key's name; see
# camera_model/README.md for what each stage does.
preset = full

# Optics (Umeda et al., Table 1). Pixel pitch follows: 2 f tan(fov/2) / pixels.
focal_mm = 2.18
fov_h_deg = 57.6
fov_v_deg = 47.8
frame_period_ms = 40

# Lens distortion: u~ = 2u / (1 + sqrt(1 - 4k(u^2+v^2))), u, v in mm.
distortion = on
distortion_k = -0.0126
distortion_bilinear = on

# Vignetting: gain 1 + k2 r^2 + k4 r^4 (r = 1 at the corner), per-pixel sd vignetting_sd r^2.
vignetting = on
vignetting_k2 = -0.22
vignetting_k4 = 0
vignetting_sd = 0.02

# Blur: sigma 1 at layer H (176 x 144) = sigma 2 at the sensor's 352 x 288.
blur = on
blur_sigma_px = 2.0
blur_radius_px = 4

# Element noise (levels of Y at 0 dB) and fixed-pattern noise.
noise = on
noise_sigma_mean = 1.3
noise_sigma_spread = 0.15
fixed_pattern = on
fixed_pattern_sd = 0.8

# Chroma noise: one draw per photosite colour of each 2 x 2 colour-filter
# quad (levels at 0 dB), into Cr and Cb by BT.601. Chosen, not measured: the
# red and green sigmas make the quad's luma noise the paper's 1.3 levels
# (0.52 x 2.5), the blue one is larger as the blue photosites are the least
# sensitive and white balance amplifies them most. Per material spread: README.
chroma_noise = on
cfa_sigma_r = 2.5
cfa_sigma_g = 2.5
cfa_sigma_b = 3.0

# Line exposure: row bands rendered so no row is off by more than band_error_px.
line_exposure = on
band_error_px = 1.0
max_bands = 288

motion_blur = on

# The settings the scene's colours are calibrated under: the ERS-210's
# power-on settings (Model Information for ERS-210, 4.1.2: white balance
# 4300 K, shutter 1/100 s, gain 0 dB), which are also Tekkotsu's ERS-2xx
# settings (tekkotsu.xml: fluorescent, mid, mid). Other settings scale the
# signal by shutter time, 6 dB gain and the white balance's colour ratio.
exposure = on
reference_shutter_s = 0.01
scene_kelvin = 4300

seed = 1

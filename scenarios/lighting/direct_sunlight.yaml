# Noon sun shining in through the corridor's windows (the paper's failing condition; Table 1 draws
# its direction per trial from the sky, see table1.yaml),
# with the diffuse daylight of daylight.yaml. The sun outside at 830 nm: ASTM G173 AM1.5 global
# tilt, 0.916 W m^-2 nm^-1; through clear float glass, about 0.8 of it (low-E glass passes far
# less; not measured for the paper's building). Sunlit floor patches light the walls beside them
# by their first diffuse bounce (docs/kinect.md).
name: direct_sunlight
ambient_spectral_irradiance_w_m2_nm: 0.0043
sun:
  azimuth_deg: 110  # from +x (along the corridor) towards +y (the window side)
  elevation_deg: 45
  spectral_irradiance_w_m2_nm: 0.916
  window_transmission: 0.8

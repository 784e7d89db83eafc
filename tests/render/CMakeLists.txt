# render_test: pure parts (camera model, pixel conversions, frustum),
# SceneRenderer on tiny MJCF models (no sim::World), and Renderer on a real
# World (tests/support/world_renderer.h).
uavtb_add_test(render_test
  SOURCES camera_model_test.cc pixel_convert_test.cc scene_renderer_test.cc scene_labels_test.cc
          view_frustum_test.cc renderer_test.cc airframe_render_test.cc environment_render_test.cc
  LIBS uavtb_render uavtb_test_support mujoco::mujoco opencv_core
  LABELS unit)
# inject_test: camera-effect injectors through their public factories; the
# motion kernels are checked against literal fspecial('motion') values.
uavtb_add_test(inject_test
  SOURCES inject_test.cc inject_defocus_test.cc inject_lens_distortion_test.cc
          inject_exposure_test.cc inject_photometric_test.cc inject_sensor_test.cc
          inject_occlusion_test.cc inject_timing_test.cc
  LIBS uavtb_render uavtb_test_support opencv_imgproc LABELS unit)
# Sub-frame injectors (exposure_blur, rolling_shutter) on a real World.
uavtb_add_test(inject_subframe_test SOURCES inject_subframe_test.cc
  LIBS uavtb_render uavtb_test_support opencv_imgproc LABELS unit)
# Infrared camera mode: apparent temperatures, sensor response, AGC.
uavtb_add_test(ir_test SOURCES ir_scene_test.cc ir_response_test.cc ir_world_test.cc
  LIBS uavtb_render uavtb_test_support opencv_imgproc LABELS unit)

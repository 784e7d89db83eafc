uavtb_add_test(core_test SOURCES rng_test.cc frames_test.cc atomic_file_test.cc sha256_test.cc LIBS uavtb_core
               LABELS unit)

# target_sources(camanim_tests PRIVATE ...)

target_sources(camanim_tests PRIVATE test_hash.cpp test_files.cpp test_json_fields.cpp test_text.cpp)

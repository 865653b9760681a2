# The module layers of docs/architecture.md, checked on src/ (needs no rendering libraries).
target_sources(camanim_tests PRIVATE layer_check.cpp test_layers.cpp)

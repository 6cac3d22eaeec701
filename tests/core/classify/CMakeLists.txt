insoled_add_test(core_classify_tests
  SOURCES
    ann_test.cpp
    apen_test.cpp
    cop_w_ceiling_test.cpp
    cop_w_threshold_test.cpp
    evaluation_test.cpp
    force_augmentation_test.cpp
    garson_test.cpp
    method_test.cpp
    off_feet_detector_test.cpp
    post_filter_test.cpp
    run_bridge_test.cpp
    sample_pipeline_learnt_test.cpp
    surrogate_test.cpp
    tam_test.cpp
    training_test.cpp
  LIBS insoled_classify)

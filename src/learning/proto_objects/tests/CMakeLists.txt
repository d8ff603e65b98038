ontogeny_test(proto_objects_tests
  SOURCES checkpoint_test.cc feature_maps_test.cc pair_tracker_test.cc graph_test.cc
          proto_object_memory_test.cc proto_object_builder_test.cc pipeline_test.cc
  LIBS ontogeny_learning)

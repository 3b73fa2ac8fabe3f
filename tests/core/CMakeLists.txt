mcid_add_test(test_random SOURCES test_random.cpp LIBS mcid::core)
mcid_add_test(test_enum_names SOURCES test_enum_names.cpp LIBS mcid::core)

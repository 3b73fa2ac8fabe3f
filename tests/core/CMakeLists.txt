mcid_add_test(test_random SOURCES test_random.cpp LIBS mcid::core)

mcid_add_test(test_qp_cases SOURCES test_qp_cases.cpp LIBS mcid::testing_qp)
mcid_add_test(test_qp_agreement SOURCES test_qp_agreement.cpp LIBS mcid::testing_qp)
mcid_add_test(test_qp_no_alloc SOURCES test_qp_no_alloc.cpp LIBS mcid::testing_qp)
mcid_add_test(test_qp_time_budget SOURCES test_qp_time_budget.cpp LIBS mcid::testing_qp)
mcid_add_test(test_qp_problem SOURCES test_qp_problem.cpp
              LIBS mcid::testing_qp mcid_deps::suitesparse)
mcid_add_test(test_cli_qp SOURCES test_cli_qp.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
mcid_add_test(test_lp_solver SOURCES test_lp_solver.cpp LIBS mcid::optimization)

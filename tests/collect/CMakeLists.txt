# The fleet collector: its names, values and shore file (no server needed), and its
# database writer against a throwaway PostgreSQL + PostGIS server
# (tests/support/pg_cluster.py, one per test process, on a Unix socket).
sf_test(test_collect fleet_schema_test.cpp fleet_database_test.cpp pg_server.cpp LINK seafuse_collect)
target_compile_definitions(test_collect PRIVATE SF_PG_CLUSTER_SCRIPT="${PROJECT_SOURCE_DIR}/tests/support/pg_cluster.py")

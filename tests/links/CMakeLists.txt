# The links a participant uses off the LAN: the shore radio link's bandwidth cap
# and discovery through a Fast DDS discovery server (fleet mode).
sf_test(test_links link_cap_test.cpp discovery_server_test.cpp LINK seafuse_runtime)

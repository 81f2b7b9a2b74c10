# DDS-Security: the files checked before Fast DDS sees them, the vessel file's
# security block, and delivery between secured participants on loopback. The
# PKI is made at test time by make_test_pki.sh with Debian's `openssl`.
sf_test(test_security
        test_pki.cpp
        check_security_files_test.cpp
        dds_security_config_test.cpp
        secure_delivery_test.cpp
        secure_input_test.cpp
        LINK seafuse_runtime)
add_dependencies(test_security linear_kf)

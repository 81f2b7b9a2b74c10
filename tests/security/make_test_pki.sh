#!/usr/bin/env bash
# Makes a throw-away DDS-Security PKI in <dir> with Debian's `openssl`, for the
# security tests (nothing here is meant for a real vessel):
#   ca.pem            the fleet's CA: identity CA and permissions CA at once
#   other-ca.pem      an unrelated CA, with its own complete world (below)
#   publisher.pem     CN=seafuse-publisher, signed by ca.pem
#   subscriber.pem    CN=seafuse-subscriber, signed by ca.pem
#   intruder.pem      CN=seafuse-subscriber too, but signed by other-ca.pem
#   feeder-intruder.pem  CN=seafuse-intruder, signed by ca.pem: a valid identity
#                     whose grant lets it publish only seafuse/intruder_boat/*
#   expired.pem       CN=seafuse-publisher, signed by ca.pem, valid in 2020 only
#   sha384-publisher.pem  CN=seafuse-publisher, signed by ca.pem with SHA-384
#   no-digsig-ca.pem  a CA whose keyUsage lacks digitalSignature (the trap), with
#                     no-digsig-publisher.pem, no-digsig-subscriber.pem and its
#                     own signed documents
#   governance.p7s, permissions.p7s                 signed by ca.pem
#   open-governance.p7s  signed by ca.pem: governance.p7s without read and write
#                     access control, so that a participant holding it skips its
#                     own checks, as a tampered stack would; protections the same
#   other-governance.p7s, other-permissions.p7s     signed by other-ca.pem
#   no-digsig-governance.p7s, no-digsig-permissions.p7s  signed by no-digsig-ca.pem
# Keys (<name>.key) are P-256: Fast DDS 2.9 accepts ecdsa-with-SHA256 and
# sha256WithRSAEncryption signatures, and EC keys are quick to make.
set -euo pipefail

dir=${1:?usage: make_test_pki.sh <dir>}
mkdir -p "$dir"
cd "$dir"

key() { openssl ecparam -name prime256v1 -genkey -noout -out "$1.key"; }

# ca <name> <common name> <keyUsage>
ca() {
  key "$1"
  openssl req -x509 -new -sha256 -key "$1.key" -days 30 -subj "/O=Seafuse Test/CN=$2" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,$3" \
    -out "$1.pem" 2>/dev/null
}

# identity <name> <common name> <ca> [<digest>]
identity() {
  key "$1"
  openssl req -new -sha256 -key "$1.key" -subj "/O=Seafuse Test/CN=$2" -out "$1.csr"
  printf 'keyUsage=critical,digitalSignature,keyAgreement\n' > "$1.ext"
  openssl x509 -req "-${4:-sha256}" -in "$1.csr" -CA "$3.pem" -CAkey "$3.key" -CAcreateserial \
    -days 30 -extfile "$1.ext" -out "$1.pem" 2>/dev/null
  rm -f "$1.csr" "$1.ext"
}

# sign <document.xml> <ca> <out.p7s>: the S/MIME form Fast DDS reads.
sign() {
  openssl smime -sign -text -in "$1" -signer "$2.pem" -inkey "$2.key" -out "$3"
}

ca ca "Seafuse Test CA" "keyCertSign,cRLSign,digitalSignature"
ca other-ca "Other CA" "keyCertSign,cRLSign,digitalSignature"
ca no-digsig-ca "No digitalSignature CA" "keyCertSign,cRLSign"

identity publisher seafuse-publisher ca
identity subscriber seafuse-subscriber ca
identity intruder seafuse-subscriber other-ca
identity feeder-intruder seafuse-intruder ca
identity sha384-publisher seafuse-publisher ca sha384
identity no-digsig-publisher seafuse-publisher no-digsig-ca
identity no-digsig-subscriber seafuse-subscriber no-digsig-ca

# An expired identity: `openssl x509` cannot back-date, `openssl ca` can.
mkdir -p expired-ca-db
: > expired-ca-db/index.txt
cat > expired-ca.cnf <<CNF
[ca]
default_ca = test
[test]
database = expired-ca-db/index.txt
new_certs_dir = expired-ca-db
serial = expired-ca-db/serial
default_md = sha256
policy = anything
[anything]
organizationName = supplied
commonName = supplied
CNF
echo 01 > expired-ca-db/serial
key expired
openssl req -new -sha256 -key expired.key -subj "/O=Seafuse Test/CN=seafuse-publisher" -out expired.csr
openssl ca -batch -config expired-ca.cnf -cert ca.pem -keyfile ca.key -in expired.csr \
  -startdate 20200101000000Z -enddate 20200102000000Z -notext -out expired.pem 2>/dev/null
rm -rf expired.csr expired-ca.cnf expired-ca-db

# Governance: nobody without a certificate from our CA joins, and everything
# (discovery, liveliness, RTPS messages, topic data) is encrypted.
cat > governance.xml <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML

# The same rules with read and write access control off.
sed -e 's|<enable_read_access_control>true|<enable_read_access_control>false|' \
    -e 's|<enable_write_access_control>true|<enable_write_access_control>false|' governance.xml > open-governance.xml

# Permissions: both subjects may publish and subscribe to every topic, from
# yesterday for two days; seafuse-intruder may subscribe to every topic and
# publish only its own boat's.
grant() {
  cat <<XML
    <grant name="$1">
      <subject_name>CN=$1,O=Seafuse Test</subject_name>
      <validity>
        <not_before>$(date -u -d yesterday +%Y-%m-%dT%H:%M:%S)</not_before>
        <not_after>$(date -u -d tomorrow +%Y-%m-%dT%H:%M:%S)</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics><topic>${2:-*}</topic></topics></publish>
        <subscribe><topics><topic>*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
XML
}
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
  echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  grant seafuse-publisher
  grant seafuse-subscriber
  grant seafuse-intruder 'seafuse/intruder_boat/*'
  echo '  </permissions>'
  echo '</dds>'
} > permissions.xml

for signer in ca other-ca no-digsig-ca; do
  prefix=${signer%ca}
  sign governance.xml "$signer" "${prefix}governance.p7s"
  sign permissions.xml "$signer" "${prefix}permissions.p7s"
done
sign open-governance.xml ca open-governance.p7s
rm -f ./*.srl

#!/usr/bin/env bash
# The DDS-Security documents of a lab (OpenSSL): a CA, one identity per
# role (actor, replay, learner, evaluator, bridge, monitor), the governance
# of each protected level and each role's permissions, signed by the CA.
# cluster.yaml `transport.security: auth | access | encrypt` with
# `transport.security_dir: DIR` uses them (docs/distributed.md, "Secured DDS").
#   deploy/security/make_pki.sh DIR [--days N]
# Writes into DIR: ca_cert.pem, ca_key.pem (keep it off the lab machines
# once the identities are issued), <role>_cert.pem, <role>_key.pem,
# governance_access.p7s, governance_encrypt.p7s, permissions_<role>.p7s.
# An existing CA in DIR is kept: rerunning issues the identities again
# under it (a new lab machine needs only DIR copied to it).
set -euo pipefail
dir=${1:?usage: make_pki.sh DIR [--days N]}
days=3650
[ "${2:-}" = --days ] && days=${3:?--days needs a number}
command -v openssl >/dev/null || { echo "make_pki.sh: openssl is missing (deploy/setup.sh installs it)" >&2; exit 1; }
mkdir -p "$dir"
cd "$dir"
roles=(actor replay learner evaluator bridge monitor)
subject() { echo "/C=XX/O=flatslide/CN=flatslide-$1"; }
# The permissions name a subject in RFC 2253 order (most specific first).
rfc2253() { echo "CN=flatslide-$1,O=flatslide,C=XX"; }

if [ ! -f ca_cert.pem ] || [ ! -f ca_key.pem ]; then
  openssl ecparam -name prime256v1 -genkey -noout -out ca_key.pem
  # digitalSignature too: without it the signed documents fail to verify.
  openssl req -x509 -new -key ca_key.pem -out ca_cert.pem -days "$days" -subj "$(subject ca)" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" 2>/dev/null
fi
ext=$(mktemp)
trap 'rm -f "$ext" ./*.csr' EXIT
printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' >"$ext"
for role in "${roles[@]}"; do
  openssl ecparam -name prime256v1 -genkey -noout -out "${role}_key.pem"
  openssl req -new -key "${role}_key.pem" -out "$role.csr" -subj "$(subject "$role")" 2>/dev/null
  openssl x509 -req -in "$role.csr" -CA ca_cert.pem -CAkey ca_key.pem -CAcreateserial \
    -out "${role}_cert.pem" -days "$days" -extfile "$ext" 2>/dev/null
done

sign() {  # sign FILE.xml -> FILE.p7s
  openssl smime -sign -text -in "$1" -out "${1%.xml}.p7s" -signer ca_cert.pem -inkey ca_key.pem
  rm -f "$1"
}

governance() {  # governance LEVEL DATA_PROTECTION
  cat >"governance_$1.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>NONE</discovery_protection_kind>
      <liveliness_protection_kind>NONE</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>false</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>$2</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
  sign "governance_$1.xml"
}
governance access NONE
governance encrypt ENCRYPT

# What each role may publish (every role reads every topic; heartbeats on
# status from all). Only the learner publishes weights, curriculum and
# commands, only actors transitions, only the replay sample replies.
declare -A publishes=(
  [actor]="*/transitions */episodes */status"
  [replay]="*/sample_reply/* */status"
  [learner]="*/weights */curriculum */sample_request */command */status"
  [evaluator]="*/eval */status"
  [bridge]="*/status"
  [monitor]="*/status"
)
topics() { for t in $1; do printf '            <topic>%s</topic>\n' "$t"; done; }
for role in "${roles[@]}"; do
  cat >"permissions_$role.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="flatslide-$role">
      <subject_name>$(rfc2253 "$role")</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2099-12-31T23:59:59</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>
          <topics>
$(topics "${publishes[$role]}")
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>*</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  sign "permissions_$role.xml"
done
echo "make_pki.sh: CA and ${#roles[@]} identities in $dir"

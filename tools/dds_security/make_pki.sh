#!/usr/bin/env bash
# make_pki.sh OUT_DIR — a test PKI and DDS Security documents for shipsim over Cyclone DDS 0.10.2's builtin
# plugins (auth: PKI-DH, access control: permissions, crypto: AES-GCM-GMAC). openssl only, no network.
#
# Writes into OUT_DIR (fixed file names; docs/dds_security.md describes every file):
#   ca.key.pem, ca.cert.pem              the test CA: identity CA and permissions CA at once (EC P-256)
#   {simulator,console,station,intruder}.key.pem / .cert.pem
#                                        identities, all signed by the CA (the intruder authenticates)
#   governance.xml  -> governance.p7s    join access control, no unauthenticated participants, rt/shipsim/*
#                                        with read/write access control and ENCRYPT data and metadata
#   permissions.xml -> permissions.p7s   simulator publishes ship_state/ship_info/sim_status/wave_field and
#                                        subscribes instructor_command and ship_info (its check for another
#                                        simulator with its ship id); console and station subscribe the four and
#                                        publish instructor_command;
#                                        intruder may join the domain but is granted nothing on rt/shipsim/*
#                                        (default DENY)
#   rogue_ca.key.pem, rogue_ca.cert.pem  a second CA, trusted by no config but intruder_forged.xml
#   governance_rogue.xml -> .p7s         the same governance, signed by the rogue CA (for intruder_forged.xml)
#   permissions_forged.xml -> .p7s       the intruder's forged permissions (console's rights) signed by the rogue
#                                        CA; intruder_forged.xml trusts the rogue CA locally, so only the peers'
#                                        check of the signature can keep it out
#   simulator.xml, console.xml, station.xml, intruder.xml, intruder_forged.xml
#                                        Cyclone configs: config/dds/loopback.xml plus the <Security> section
#
# Idempotent: keys and certificates that exist and verify against the CA are kept (so a config made earlier keeps
# working); documents are re-signed only when their text changed. --force starts from scratch.
# Environment: DDS_SECURITY_LIBDIR  where libdds_security_{auth,ac,crypto}.so are (default: the Debian package's
# directory next to libddsc, e.g. /usr/lib/x86_64-linux-gnu/libddsc0debian). Cyclone loads the plugins with
# dlopen(): a bare name ("dds_security_auth") becomes libdds_security_auth.so on the loader's path, which does not
# include Debian's subdirectory, so the configs name the plugins by absolute path.
set -euo pipefail

usage() { echo "Usage: $0 [--force] OUT_DIR" >&2; }
force=0
out=""
while (($#)); do
  case $1 in
    --force) force=1; shift ;;
    -h | --help) usage; exit 0 ;;
    -*) usage; exit 2 ;;
    *) [[ -z $out ]] || { usage; exit 2; }; out=$1; shift ;;
  esac
done
[[ -n $out ]] || { usage; exit 2; }
command -v openssl >/dev/null || { echo "make_pki.sh: openssl not found" >&2; exit 1; }

mkdir -p "$out"
out=$(cd "$out" && pwd)
umask 077  # private keys

# The plugin directory.
libdir=${DDS_SECURITY_LIBDIR:-}
if [[ -z $libdir ]]; then
  for d in /usr/lib/"$(gcc -print-multiarch 2>/dev/null || echo x86_64-linux-gnu)"/libddsc0debian \
           /usr/lib/x86_64-linux-gnu/libddsc0debian /usr/lib/aarch64-linux-gnu/libddsc0debian /usr/local/lib /usr/lib; do
    if [[ -f $d/libdds_security_auth.so ]]; then libdir=$d; break; fi
  done
fi
for p in auth ac crypto; do
  [[ -f $libdir/libdds_security_$p.so ]] || {
    echo "make_pki.sh: libdds_security_$p.so not found (set DDS_SECURITY_LIBDIR)" >&2; exit 1; }
done

if ((force)); then
  rm -f "$out"/{ca,rogue_ca,simulator,console,station,intruder}.{key,cert}.pem "$out"/*.p7s "$out"/*.xml "$out"/*.srl
fi

DAYS=3650
SUBJ_O="/C=NO/O=shipsim"

# A private key (EC P-256: Cyclone 0.10.2's auth plugin takes RSA-2048 or prime256v1).
make_key() { [[ -f $1 ]] || openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; }

# A self-signed CA, kept if it is still valid for a day and matches its key. digitalSignature: it also signs the
# S/MIME documents, and PKCS7_verify (openssl and Cyclone alike) checks the signer for the S/MIME purpose.
make_ca() {
  local name=$1 cn=$2
  local key=$out/$name.key.pem crt=$out/$name.cert.pem
  if [[ -f $crt && -f $key ]] && openssl x509 -in "$crt" -noout -checkend 86400 >/dev/null 2>&1 &&
     [[ $(openssl x509 -in "$crt" -noout -pubkey) == $(openssl pkey -in "$key" -pubout) ]]; then
    return 0
  fi
  rm -f "$crt"
  make_key "$key"
  openssl req -new -x509 -key "$key" -out "$crt" -days $DAYS -sha256 -subj "$SUBJ_O/CN=$cn" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" 2>/dev/null
  # everything signed by an old CA is now invalid
  [[ $name != ca ]] || rm -f "$out"/{simulator,console,station,intruder}.cert.pem "$out"/governance.p7s "$out"/permissions.p7s
}

# An identity certificate signed by the CA, kept if it verifies and matches its key.
make_identity() {
  local who=$1
  local key=$out/$who.key.pem crt=$out/$who.cert.pem
  if [[ -f $crt && -f $key ]] && openssl verify -CAfile "$out/ca.cert.pem" "$crt" >/dev/null 2>&1 &&
     openssl x509 -in "$crt" -noout -checkend 86400 >/dev/null 2>&1 &&
     [[ $(openssl x509 -in "$crt" -noout -pubkey) == $(openssl pkey -in "$key" -pubout) ]]; then
    return 0
  fi
  make_key "$key"
  local ext
  ext=$(mktemp)
  printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' > "$ext"
  openssl req -new -key "$key" -subj "$SUBJ_O/CN=$who" 2>/dev/null |
    openssl x509 -req -CA "$out/ca.cert.pem" -CAkey "$out/ca.key.pem" -CAcreateserial -CAserial "$out/ca.srl" \
      -days $DAYS -sha256 -extfile "$ext" -out "$crt" 2>/dev/null
  rm -f "$ext"
}

# Writes $2 from stdin only if the text changed (then the signature, $3, is remade), and S/MIME-signs it with CA $4.
write_signed() {
  local xml=$out/$1 p7s=$out/$2 ca=$3 tmp
  tmp=$(mktemp)
  cat > "$tmp"
  if [[ -f $xml ]] && cmp -s "$tmp" "$xml" && [[ -f $p7s ]] &&
     openssl smime -verify -in "$p7s" -CAfile "$out/$ca.cert.pem" -out /dev/null >/dev/null 2>&1; then
    rm -f "$tmp"
    return 0
  fi
  mv "$tmp" "$xml"
  chmod 644 "$xml"
  openssl smime -sign -text -in "$xml" -out "$p7s" -signer "$out/$ca.cert.pem" -inkey "$out/$ca.key.pem"
  chmod 644 "$p7s"
}

make_ca ca "shipsim test CA"
make_ca rogue_ca "rogue CA"
for who in simulator console station intruder; do make_identity "$who"; done
chmod 644 "$out"/*.cert.pem

# Domains the documents cover: every id Cyclone accepts (0..230; 231 or more makes the plugin reject the whole
# document as "Can not parse governance file"); tests pick their own.
DOMAINS='<domains><id_range><min>0</min><max>230</max></id_range></domains>'

write_signed governance.xml governance.p7s ca <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- shipsim DDS Security governance (tools/dds_security/make_pki.sh; docs/dds_security.md). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $DOMAINS
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>rt/shipsim/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
        <!-- any other topic: access controlled too, so nothing is open by accident -->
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
EOF

# Subject names as Cyclone compares them: name=value pairs, order free, no spaces.
subject() { echo "C=NO,O=shipsim,CN=$1"; }
topics() { local t; printf '<topics>'; for t in "$@"; do printf '<topic>rt/shipsim/%s</topic>' "$t"; done; printf '</topics>'; }
VALIDITY='<validity><not_before>2024-01-01T00:00:00</not_before><not_after>2034-01-01T00:00:00</not_after></validity>'
PUB_SIM=$(topics ship_state ship_info sim_status wave_field)
CMD=$(topics instructor_command)
# ship_info too: the bridge reads ShipInfo to notice another simulator publishing its own ship id (docs/dds.md)
SUB_SIM=$(topics instructor_command ship_info)

grant() {  # NAME SUBJECT-CN PUBLISH-TOPICS SUBSCRIBE-TOPICS
  cat <<EOF
    <grant name="$1">
      <subject_name>$(subject "$2")</subject_name>
      $VALIDITY
      <allow_rule>
        $DOMAINS
        <publish>$3</publish>
        <subscribe>$4</subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
EOF
}

permissions() {
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- shipsim DDS Security permissions (tools/dds_security/make_pki.sh; docs/dds_security.md). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
$(cat)
  </permissions>
</dds>
EOF
}

{
  grant shipsim_simulator simulator "$PUB_SIM" "$SUB_SIM"
  grant shipsim_console console "$CMD" "$PUB_SIM"
  # `shipsim station` (docs/station.md): the console's rights, under an identity of its own
  grant shipsim_station station "$CMD" "$PUB_SIM"
  # May join the domain (so it is authenticated and discovered) but publishes and subscribes to nothing of ours.
  grant shipsim_intruder intruder "<topics><topic>rt/intruder/none</topic></topics>" \
    "<topics><topic>rt/intruder/none</topic></topics>"
} | permissions | write_signed permissions.xml permissions.p7s ca

# The intruder's forgery: console rights for its own subject, signed by the rogue CA.
grant shipsim_intruder intruder "$CMD" "$PUB_SIM" | permissions |
  write_signed permissions_forged.xml permissions_forged.p7s rogue_ca

# The governance document must be signed by the permissions CA every peer trusts; the forged config trusts only the
# rogue CA locally, so it needs a copy of the governance signed by that CA.
write_signed governance_rogue.xml governance_rogue.p7s rogue_ca < "$out/governance.xml"

# Cyclone configs: loopback.xml's settings plus <Security>.
config() {  # FILE CERT-NAME PERMISSIONS-CA PERMISSIONS-P7S GOVERNANCE-P7S COMMENT
  cat > "$out/$1.tmp" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- shipsim, Cyclone DDS 0.10.2, DDS Security as "$2" ($6).
     Generated by tools/dds_security/make_pki.sh; docs/dds_security.md. Loopback only, no multicast, as
     config/dds/loopback.xml. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface name="lo" multicast="false"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <EnableMulticastLoopback>false</EnableMulticastLoopback>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers><Peer Address="127.0.0.1"/></Peers>
    </Discovery>
    <Security>
      <Authentication>
        <Library path="$libdir/libdds_security_auth.so" initFunction="init_authentication"
                 finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$out/ca.cert.pem</IdentityCA>
        <IdentityCertificate>file:$out/$2.cert.pem</IdentityCertificate>
        <PrivateKey>file:$out/$2.key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$libdir/libdds_security_ac.so" initFunction="init_access_control"
                 finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$out/$3.cert.pem</PermissionsCA>
        <Governance>file:$out/$5</Governance>
        <Permissions>file:$out/$4</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$libdir/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
EOF
  if cmp -s "$out/$1.tmp" "$out/$1.xml"; then rm -f "$out/$1.tmp"; else mv "$out/$1.tmp" "$out/$1.xml"; fi
  chmod 644 "$out/$1.xml"
}
config simulator simulator ca permissions.p7s governance.p7s "the simulator"
config console console ca permissions.p7s governance.p7s "a bridge console / instructor station"
config station station ca permissions.p7s governance.p7s "the instructor station in the browser (shipsim station)"
config intruder intruder ca permissions.p7s governance.p7s "authenticated, granted nothing on rt/shipsim/*"
config intruder_forged intruder rogue_ca permissions_forged.p7s governance_rogue.p7s \
  "forged permissions from an untrusted CA, trusted only by itself"

# Self-check: every certificate and document verifies against its CA.
for who in simulator console station intruder; do
  openssl verify -CAfile "$out/ca.cert.pem" "$out/$who.cert.pem" >/dev/null
done
openssl smime -verify -in "$out/governance.p7s" -CAfile "$out/ca.cert.pem" -out /dev/null 2>/dev/null
openssl smime -verify -in "$out/permissions.p7s" -CAfile "$out/ca.cert.pem" -out /dev/null 2>/dev/null
if openssl smime -verify -in "$out/permissions_forged.p7s" -CAfile "$out/ca.cert.pem" -out /dev/null >/dev/null 2>&1; then
  echo "make_pki.sh: forged permissions verify against the real CA?" >&2; exit 1
fi
echo "make_pki.sh: PKI and configs in $out (plugins from $libdir)"

#pragma once
// DDS-Security for a participant: the builtin plugins (PKI-DH authentication,
// Access-Permissions, AES-GCM-GMAC) fed from one enclave of a keystore laid out like SROS2's
// (scripts/make-keystore, SECURITY.md):
//
//   KEYSTORE/enclaves/NAME/{cert.pem, key.pem, identity_ca.cert.pem, permissions_ca.cert.pem,
//                           governance.p7s, permissions.p7s}
//
// Fast DDS, given a bad file, logs and refuses the participant without saying which file;
// the enclave is checked here first, so a process fails at start-up with one line naming the
// file and what is wrong with it.

#include <string>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace convoy::dds {

struct EnclaveFiles {
  std::string dir;
  std::string identity_ca;  ///< CA that signed every identity
  std::string certificate;  ///< this process's identity
  std::string private_key;
  std::string permissions_ca;  ///< CA that signed governance and permissions
  std::string governance;      ///< S/MIME-signed governance document
  std::string permissions;     ///< S/MIME-signed permissions of this identity
};

/// The files of enclave `identity` in `keystore`. Throws convoy::ConfigError naming the
/// keystore, or the first file that is missing.
EnclaveFiles enclave_files(const std::string& keystore, const std::string& identity);

/// Checks that the certificate is signed by the identity CA and valid now, that the key is the
/// certificate's, and that governance and permissions are signed by the permissions CA.
/// Throws convoy::ConfigError naming the file and the reason (e.g. "certificate expired on
/// 2020-01-02 00:00:00 UTC").
void check_enclave(const EnclaveFiles& files);

/// The PKI-DH handshake sends the certificate and the permissions document in one message,
/// which Fast DDS 2.9 does not fragment: throws convoy::ConfigError naming the profile when
/// every transport of `qos` carries smaller messages than it needs.
void check_handshake_fits(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                          const EnclaveFiles& files, const std::string& profile);

/// Adds the builtin security plugins and their file properties for `files` to `qos`.
void install_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const EnclaveFiles& files);

}  // namespace convoy::dds

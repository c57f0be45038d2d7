#include "convoy/dds/security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "convoy/common/validation.h"

namespace convoy::dds {

namespace fs = std::filesystem;

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

[[noreturn]] void fail(const std::string& file, const std::string& why) {
  throw ConfigError("--secure: " + file + ": " + why);
}

std::string openssl_reason() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "not readable";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

Bio open(const std::string& file) {
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) fail(file, "cannot open");
  return bio;
}

X509Ptr read_cert(const std::string& file) {
  Bio bio = open(file);
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) fail(file, "not a PEM certificate (" + openssl_reason() + ")");
  return cert;
}

std::string time_text(const ASN1_TIME* t) {
  Bio bio(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(bio.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

StorePtr store_of(const std::string& ca_file) {
  StorePtr store(X509_STORE_new());
  X509Ptr ca = read_cert(ca_file);
  X509_STORE_add_cert(store.get(), ca.get());
  return store;
}

void check_certificate(const EnclaveFiles& f) {
  X509Ptr cert = read_cert(f.certificate);
  StorePtr store = store_of(f.identity_ca);
  StoreCtxPtr ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) != 1) {
    const int err = X509_STORE_CTX_get_error(ctx.get());
    std::string why = X509_verify_cert_error_string(err);
    if (err == X509_V_ERR_CERT_HAS_EXPIRED) {
      why = "certificate expired on " + time_text(X509_get0_notAfter(cert.get()));
    } else if (err == X509_V_ERR_CERT_NOT_YET_VALID) {
      why = "certificate not valid before " + time_text(X509_get0_notBefore(cert.get()));
    } else if (err == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY ||
               err == X509_V_ERR_CERT_SIGNATURE_FAILURE) {
      why = "certificate not signed by the identity CA " + f.identity_ca + " (" + why + ")";
    }
    fail(f.certificate, why);
  }
  Bio bio = open(f.private_key);
  KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) fail(f.private_key, "not a PEM private key (" + openssl_reason() + ")");
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    fail(f.private_key, "is not the key of " + f.certificate);
  }
}

void check_signed(const std::string& file, const std::string& ca_file) {
  Bio bio = open(file);
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &content));
  Bio content_owner(content);
  if (!p7) fail(file, "not an S/MIME signed document (" + openssl_reason() + ")");
  StorePtr store = store_of(ca_file);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    fail(file, "not signed by the permissions CA " + ca_file + " (" + openssl_reason() + ")");
  }
}

}  // namespace

EnclaveFiles enclave_files(const std::string& keystore, const std::string& identity) {
  std::error_code ec;
  if (!fs::is_directory(fs::path(keystore) / "enclaves", ec)) {
    throw ConfigError("--secure: " + keystore +
                      ": not a keystore (no enclaves/; make one with scripts/make-keystore)");
  }
  const fs::path dir = fs::path(keystore) / "enclaves" / identity;
  if (identity.empty() || !fs::is_directory(dir, ec)) {
    throw ConfigError("--secure: " + keystore + ": no enclave '" + identity +
                      "' (scripts/make-keystore --enclave " + identity + ":ROLE " + keystore + ")");
  }
  EnclaveFiles f;
  f.dir = dir.string();
  f.identity_ca = (dir / "identity_ca.cert.pem").string();
  f.certificate = (dir / "cert.pem").string();
  f.private_key = (dir / "key.pem").string();
  f.permissions_ca = (dir / "permissions_ca.cert.pem").string();
  f.governance = (dir / "governance.p7s").string();
  f.permissions = (dir / "permissions.p7s").string();
  for (const std::string* file : {&f.identity_ca, &f.certificate, &f.private_key, &f.permissions_ca,
                                  &f.governance, &f.permissions}) {
    if (!fs::is_regular_file(*file, ec)) throw ConfigError("--secure: " + *file + ": missing");
  }
  return f;
}

void check_enclave(const EnclaveFiles& files) {
  check_certificate(files);
  check_signed(files.governance, files.permissions_ca);
  check_signed(files.permissions, files.permissions_ca);
}

void check_handshake_fits(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                          const EnclaveFiles& files, const std::string& profile) {
  if (qos.transport().use_builtin_transports) return;  // UDP's default: 64 kB
  std::error_code ec;
  // Both documents, and about 1 kB of keys, challenges, signature and headers.
  const auto need =
      fs::file_size(files.certificate, ec) + fs::file_size(files.permissions, ec) + 1024;
  std::uint32_t largest = 0;
  for (const auto& t : qos.transport().user_transports) {
    largest = std::max(largest, t->max_message_size());
  }
  if (largest < need) {
    throw ConfigError("--secure: participant profile '" + profile + "' sends messages of at most " +
                      std::to_string(largest) + " B, and the DDS-Security handshake needs about " +
                      std::to_string(need) +
                      " B in one message (use convoy_participant_udp_secure, or a larger "
                      "maxMessageSize)");
  }
}

void install_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const EnclaveFiles& f) {
  auto& props = qos.properties().properties();
  auto add = [&props](const std::string& name, const std::string& value) {
    props.emplace_back(name, value);
  };
  const auto file = [](const std::string& path) { return "file://" + fs::absolute(path).string(); };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file(f.identity_ca));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(f.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", file(f.private_key));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(f.permissions_ca));
  add("dds.sec.access.builtin.Access-Permissions.governance", file(f.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", file(f.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace convoy::dds

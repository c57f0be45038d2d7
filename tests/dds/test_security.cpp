// The enclave checks of security.h against keystores made by scripts/make-keystore: what a
// process is refused at start-up, with the file and the reason in one line.

#include "convoy/dds/security.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "convoy/common/validation.h"

namespace convoy::dds {
namespace {

namespace fs = std::filesystem;

// One keystore for the suite (openssl takes a second); each test copies what it breaks.
class EnclaveCheck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("convoy_test_security_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    run(std::string(CONVOY_SOURCE_DIR) + "/scripts/make-keystore --agents 2 " + ks() +
        " > /dev/null");
    run(std::string(CONVOY_SOURCE_DIR) +
        "/scripts/make-keystore --agents 0 --enclave abe:vehicle " + (dir_ / "other").string() +
        " > /dev/null");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static void run(const std::string& cmd) { ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd; }
  static std::string ks() { return (dir_ / "ks").string(); }

  // The error check_enclave(enclave_files(...)) throws, or "" if none.
  static std::string error_of(const std::string& keystore, const std::string& identity) {
    try {
      check_enclave(enclave_files(keystore, identity));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  static inline fs::path dir_;
};

TEST_F(EnclaveCheck, AVehicleOfTheMissionHasAnEnclaveThatPasses) {
  EXPECT_EQ(error_of(ks(), "abe"), "");
  EXPECT_EQ(error_of(ks(), "sim_server"), "");
  EXPECT_EQ(error_of(ks(), "ground_station"), "");
}

TEST_F(EnclaveCheck, NamesTheMissingKeystoreEnclaveOrFile) {
  EXPECT_NE(error_of((dir_ / "none").string(), "abe").find("not a keystore"), std::string::npos);
  EXPECT_NE(error_of(ks(), "zed").find("no enclave 'zed'"), std::string::npos);
  const fs::path copy = dir_ / "ks_missing";
  fs::remove_all(copy);
  fs::copy(ks(), copy, fs::copy_options::recursive);
  fs::remove(copy / "enclaves" / "abe" / "permissions.p7s");
  const std::string e = error_of(copy.string(), "abe");
  EXPECT_NE(e.find("permissions.p7s: missing"), std::string::npos) << e;
}

TEST_F(EnclaveCheck, RefusesACertificateOfAnotherCaAndAKeyThatIsNotItsOwn) {
  const fs::path copy = dir_ / "ks_rogue";
  fs::remove_all(copy);
  fs::copy(ks(), copy, fs::copy_options::recursive);
  const fs::path abe = copy / "enclaves" / "abe";
  fs::copy_file(dir_ / "other" / "enclaves" / "abe" / "cert.pem", abe / "cert.pem",
                fs::copy_options::overwrite_existing);
  std::string e = error_of(copy.string(), "abe");
  EXPECT_NE(e.find("cert.pem: certificate not signed by the identity CA"), std::string::npos) << e;
  fs::copy_file(fs::path(ks()) / "enclaves" / "abe" / "cert.pem", abe / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(fs::path(ks()) / "enclaves" / "ben" / "key.pem", abe / "key.pem",
                fs::copy_options::overwrite_existing);
  e = error_of(copy.string(), "abe");
  EXPECT_NE(e.find("key.pem: is not the key of"), std::string::npos) << e;
}

TEST_F(EnclaveCheck, RefusesPermissionsSignedByAnotherCaOrAltered) {
  const fs::path copy = dir_ / "ks_perm";
  fs::remove_all(copy);
  fs::copy(ks(), copy, fs::copy_options::recursive);
  const fs::path abe = copy / "enclaves" / "abe";
  fs::copy_file(dir_ / "other" / "enclaves" / "abe" / "permissions.p7s", abe / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  std::string e = error_of(copy.string(), "abe");
  EXPECT_NE(e.find("permissions.p7s: not signed by the permissions CA"), std::string::npos) << e;
  // A grant widened by hand after signing.
  std::ifstream in(fs::path(ks()) / "enclaves" / "abe" / "permissions.p7s");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("convoy/bid");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "convoy/*  ");
  std::ofstream(abe / "permissions.p7s") << text;
  e = error_of(copy.string(), "abe");
  EXPECT_NE(e.find("permissions.p7s: not signed by the permissions CA"), std::string::npos) << e;
}

TEST_F(EnclaveCheck, InstallsTheThreeBuiltinPluginsWithFileUris) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  install_security(qos, enclave_files(ks(), "abe"));
  std::map<std::string, std::string> props;
  for (const auto& p : qos.properties().properties()) props[p.name()] = p.value();
  EXPECT_EQ(props["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(props["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(props["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  EXPECT_EQ(props["dds.sec.auth.builtin.PKI-DH.identity_certificate"].rfind("file:///", 0), 0u);
  EXPECT_NE(props["dds.sec.access.builtin.Access-Permissions.permissions"].find(
                "enclaves/abe/permissions.p7s"),
            std::string::npos);
}

}  // namespace
}  // namespace convoy::dds

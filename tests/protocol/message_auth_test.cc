// Signing and verifying messages: HMAC-SHA256 against RFC 4231, the trailer,
// tampering, wrong keys, other runs and channels, and the key file's rules.
#include "protocol/message_auth.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <fleet/robot_command_t.hpp>
#include <gtest/gtest.h>

#include "protocol/key_file.h"

namespace fleet::protocol {
namespace {

std::string hex(const Bytes& bytes) {
  static const char* kDigits = "0123456789abcdef";
  std::string out;
  for (uint8_t b : bytes) {
    out.push_back(kDigits[b >> 4]);
    out.push_back(kDigits[b & 15]);
  }
  return out;
}

Bytes text_bytes(const std::string& text) { return Bytes(text.begin(), text.end()); }

std::string hmac_hex(const Bytes& key, const Bytes& data) {
  return hex(hmac_sha256(key.data(), key.size(), data.data(), data.size()));
}

Bytes secret32() {
  Bytes secret;
  for (int i = 0; i < 32; ++i) secret.push_back(static_cast<uint8_t>(i));
  return secret;
}

TEST(MessageAuth, HmacSha256MatchesRfc4231) {
  EXPECT_EQ(hmac_hex(Bytes(20, 0x0b), text_bytes("Hi There")),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");  // case 1
  EXPECT_EQ(hmac_hex(text_bytes("Jefe"), text_bytes("what do ya want for nothing?")),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");  // case 2
  EXPECT_EQ(hmac_hex(Bytes(20, 0xaa), Bytes(50, 0xdd)),
            "773ea91e36800e46854db8ebd09181a72959098b3ef8c122d9635514ced565fe");  // case 3
  EXPECT_EQ(hmac_hex(Bytes(131, 0xaa), text_bytes("Test Using Larger Than Block-Size Key - Hash Key First")),
            "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");  // case 6
}

// The same vector as tests/launcher/test_auth.py: the Python side signs alike.
TEST(MessageAuth, TrailerIsMagicAndTheTagOfChannelAndPayloadUnderTheRunKey) {
  const MessageAuth auth(secret32(), "run-1");
  const Bytes payload = text_bytes("payload");
  Bytes out;
  auth.sign("FLEET_COMMAND_0", payload.data(), payload.size(), out);
  ASSERT_EQ(out.size(), payload.size() + kAuthTrailerSize);
  EXPECT_EQ(std::string(out.begin(), out.begin() + 7), "payload");
  EXPECT_EQ(std::string(out.begin() + 7, out.begin() + 11), "FLA1");
  EXPECT_EQ(hex(Bytes(out.begin() + 11, out.end())),
            "96a6cd0c61869b81f08a23937cd5af28b14093598452e02365ff661aa8f1099f");
  EXPECT_EQ(auth.verify("FLEET_COMMAND_0", out.data(), out.size()), payload.size());
}

TEST(MessageAuth, ATamperedByteTheWrongKeyRunOrChannelAndNoTrailerFail) {
  const MessageAuth auth(secret32(), "run-1");
  fleet::robot_command_t command;
  command.run_id = "run-1";
  command.tick = 42;
  command.forward_force_n = 10.0;
  Bytes signed_bytes;
  auth.sign_message("FLEET_COMMAND_0", command, signed_bytes);
  ASSERT_TRUE(auth.verify("FLEET_COMMAND_0", signed_bytes.data(), signed_bytes.size()));

  for (size_t i = 0; i < signed_bytes.size(); ++i) {
    Bytes tampered = signed_bytes;
    tampered[i] ^= 0x01;
    EXPECT_FALSE(auth.verify("FLEET_COMMAND_0", tampered.data(), tampered.size())) << "byte " << i;
  }
  Bytes other_secret = secret32();
  other_secret[0] ^= 0xff;
  EXPECT_FALSE(MessageAuth(other_secret, "run-1").verify("FLEET_COMMAND_0", signed_bytes.data(), signed_bytes.size()));
  EXPECT_FALSE(MessageAuth(secret32(), "run-2").verify("FLEET_COMMAND_0", signed_bytes.data(), signed_bytes.size()));
  EXPECT_FALSE(auth.verify("FLEET_COMMAND_1", signed_bytes.data(), signed_bytes.size()));
  const size_t payload = signed_bytes.size() - kAuthTrailerSize;
  EXPECT_FALSE(auth.verify("FLEET_COMMAND_0", signed_bytes.data(), payload)) << "unsigned";
  EXPECT_FALSE(auth.verify("FLEET_COMMAND_0", signed_bytes.data(), signed_bytes.size() - 1)) << "cut";
  EXPECT_FALSE(auth.verify("FLEET_COMMAND_0", signed_bytes.data(), 3)) << "shorter than a trailer";
}

TEST(MessageAuth, DecodersIgnoreTheTrailerAndTheLogReadersSizeDropsIt) {
  const MessageAuth auth(secret32(), "run-1");
  fleet::robot_command_t command;
  command.run_id = "run-1";
  command.tick = 7;
  command.turn_force_n = -3.5;
  Bytes signed_bytes;
  auth.sign_message("FLEET_COMMAND_0", command, signed_bytes);
  fleet::robot_command_t decoded;
  const int size = static_cast<int>(signed_bytes.size());
  EXPECT_EQ(decoded.decode(signed_bytes.data(), 0, size), command.getEncodedSize());
  EXPECT_EQ(decoded.tick, 7);
  EXPECT_EQ(decoded.turn_force_n, -3.5);
  EXPECT_TRUE(has_auth_trailer(signed_bytes.data(), signed_bytes.size()));
  EXPECT_EQ(payload_size(signed_bytes.data(), signed_bytes.size()), static_cast<size_t>(command.getEncodedSize()));
  EXPECT_FALSE(has_auth_trailer(signed_bytes.data(), signed_bytes.size() - kAuthTrailerSize));
}

TEST(MessageAuth, WithoutASecretItIsOff) {
  const MessageAuth off;
  EXPECT_FALSE(off.enabled());
  EXPECT_FALSE(MessageAuth(Bytes{}, "run-1").enabled());
  const Bytes data = text_bytes("anything at all, and long enough for a trailer to fit in it");
  EXPECT_FALSE(off.verify("FLEET_HELLO", data.data(), data.size()));
}

TEST(MessageAuth, SecretIsHexWhenTheFileIsOnlyHexDigitsElseRawBytes) {
  EXPECT_EQ(parse_secret(std::string(64, 'a') + "\n"), Bytes(32, 0xaa));
  EXPECT_EQ(parse_secret("  " + std::string(64, 'F') + "  "), Bytes(32, 0xff));
  const std::string raw = "a passphrase of more than thirty-two bytes";
  EXPECT_EQ(parse_secret(raw), text_bytes(raw));
  EXPECT_THROW(parse_secret(std::string(62, 'a')), std::invalid_argument) << "31 bytes of hex";
  EXPECT_THROW(parse_secret("short"), std::invalid_argument);
  EXPECT_THROW(parse_secret(""), std::invalid_argument);
  try {
    parse_secret(std::string(40, '0'));
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "the secret has 20 bytes, at least 32 needed (tools/fleet keygen FILE makes one)");
  }
}

TEST(MessageAuth, AKeyOnlyItsOwnerMayReadIsAccepted) {
  EXPECT_EQ(key_mode_problem(S_IFREG | 0600), "");
  EXPECT_EQ(key_mode_problem(S_IFREG | 0400), "");
  EXPECT_EQ(key_mode_problem(S_IFREG | 0644), "mode 0644 lets group or others read it (chmod 600 the file)");
  EXPECT_NE(key_mode_problem(S_IFREG | 0640), "");
  EXPECT_NE(key_mode_problem(S_IFREG | 0602), "");
}

class KeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("fleet_key_file_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text, unsigned mode) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    ::chmod(path.c_str(), mode);
    return path;
  }
  std::string error_of(const std::string& path) {
    try {
      read_key_file(path);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(KeyFile, AGoodFileGivesItsSecret) {
  EXPECT_EQ(read_key_file(write("good", std::string(64, 'b') + "\n", 0600)), Bytes(32, 0xbb));
}

TEST_F(KeyFile, AMissingShortOrOpenFileIsOneLineNamingIt) {
  const std::string missing = (dir_ / "missing").string();
  EXPECT_EQ(error_of(missing), "--auth-key " + missing + ": No such file or directory");
  const std::string open = write("open", std::string(64, 'b'), 0644);
  EXPECT_EQ(error_of(open), "--auth-key " + open + ": mode 0644 lets group or others read it (chmod 600 the file)");
  const std::string short_key = write("short", "abcd\n", 0600);
  EXPECT_EQ(error_of(short_key),
            "--auth-key " + short_key + ": the secret has 2 bytes, at least 32 needed (tools/fleet keygen FILE makes one)");
  EXPECT_EQ(error_of(dir_.string()), "--auth-key " + dir_.string() + ": not a regular file");
}

}  // namespace
}  // namespace fleet::protocol

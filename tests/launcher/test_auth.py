"""Signed messages on the Python side: the SDK's fleet_agent/auth.py (the same vectors as
tests/protocol/message_auth_test.cc), `tools/fleet keygen`, and `run --auth-key` handing the key
to the world and every agent (fakes)."""

import os
import stat
import sys
import unittest

import launcher_support
from launcher_support import LauncherTestCase

sys.path.insert(0, str(launcher_support.ROOT / "agent" / "python"))
from fleet_agent import auth as fleet_auth  # noqa: E402 (standard library only: no LCM needed)

SECRET = bytes(range(32))
KEY_TEXT = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff\n"


class SignAndVerify(unittest.TestCase):

    def test_the_trailer_matches_the_cpp_side(self):
        key = fleet_auth.run_key(SECRET, "run-1")
        self.assertEqual(key.hex(),
                         "4b2ebc5958bff542484ba81ea9504225c632275911dc3e7a3a275d29935f12b5")
        signed = fleet_auth.sign(key, "FLEET_COMMAND_0", b"payload")
        self.assertEqual(signed[:11], b"payloadFLA1")
        self.assertEqual(signed[11:].hex(),
                         "96a6cd0c61869b81f08a23937cd5af28b14093598452e02365ff661aa8f1099f")
        self.assertEqual(fleet_auth.verify(key, "FLEET_COMMAND_0", signed), b"payload")
        self.assertTrue(fleet_auth.has_trailer(signed))

    def test_tampering_another_run_channel_or_no_trailer_fail(self):
        key = fleet_auth.run_key(SECRET, "run-1")
        signed = fleet_auth.sign(key, "FLEET_COMMAND_0", b"some encoded message")
        for i in range(len(signed)):
            tampered = bytearray(signed)
            tampered[i] ^= 1
            self.assertIsNone(fleet_auth.verify(key, "FLEET_COMMAND_0", bytes(tampered)), i)
        self.assertIsNone(fleet_auth.verify(fleet_auth.run_key(SECRET, "run-2"),
                                            "FLEET_COMMAND_0", signed))
        self.assertIsNone(fleet_auth.verify(key, "FLEET_COMMAND_1", signed))
        self.assertIsNone(fleet_auth.verify(key, "FLEET_COMMAND_0", b"some encoded message"))
        self.assertIsNone(fleet_auth.verify(key, "FLEET_COMMAND_0", b"short"))

    def test_secret_is_hex_when_only_hex_digits_else_raw(self):
        self.assertEqual(fleet_auth.parse_secret(b"aa" * 32 + b"\n"), b"\xaa" * 32)
        raw = b"a passphrase of more than thirty-two bytes"
        self.assertEqual(fleet_auth.parse_secret(raw), raw)
        with self.assertRaisesRegex(ValueError, "the secret has 4 bytes, at least 32 needed"):
            fleet_auth.parse_secret(b"00112233\n")


class KeyFiles(LauncherTestCase):

    def write(self, name, text, mode):
        path = self.tmp / name
        path.write_text(text)
        path.chmod(mode)
        return path

    def test_load_refuses_missing_open_and_short_files_in_one_line(self):
        self.assertEqual(fleet_auth.load_key_file(self.write("ok.key", KEY_TEXT, 0o600)),
                         bytes.fromhex(KEY_TEXT.strip()))
        cases = [(self.tmp / "missing.key", "No such file or directory"),
                 (self.write("open.key", KEY_TEXT, 0o644),
                  "mode 0644 lets group or others read it (chmod 600 the file)"),
                 (self.write("short.key", "0011\n", 0o600), "the secret has 2 bytes")]
        for path, problem in cases:
            with self.assertRaises(fleet_auth.KeyFileError) as caught:
                fleet_auth.load_key_file(str(path))
            self.assertIn(f"--auth-key {path}: {problem}", str(caught.exception))
            self.assertNotIn("\n", str(caught.exception))

    def test_keygen_makes_a_0600_key_prints_how_to_copy_it_and_never_overwrites(self):
        path = self.tmp / "fleet.key"
        result = self.fleet("keygen", str(path))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(stat.S_IMODE(os.stat(path).st_mode), 0o600)
        self.assertEqual(len(fleet_auth.load_key_file(str(path))), 32)
        self.assertIn(f"scp -p {path} HOST:{path}", result.stdout)
        self.assertIn("chmod 600", result.stdout)
        before = path.read_text()
        again = self.fleet("keygen", str(path))
        self.assertEqual(again.returncode, 2)
        self.assertIn("exists", again.stderr)
        self.assertEqual(path.read_text(), before)
        bare = self.fleet("keygen")
        self.assertEqual((bare.returncode, bare.stdout, bare.stderr.strip()),
                         (2, "", "keygen: needs FILE (usage: tools/fleet keygen FILE)"))

    def test_run_hands_the_key_to_the_world_and_every_agent(self):
        key = self.write("fleet.key", KEY_TEXT, 0o600)
        result = self.fleet(*self.run_args("--agents", "2", "--auth-key", str(key)))
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("sim", "agent-0", "agent-1"):
            argv = self.recorded(name)
            self.assertEqual(argv[argv.index("--auth-key") + 1], str(key), name)

    def test_run_without_a_key_passes_none(self):
        result = self.fleet(*self.run_args("--agents", "1"))
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("sim", "agent-0"):
            self.assertNotIn("--auth-key", self.recorded(name))

    def test_run_with_a_bad_key_file_is_one_line_and_starts_nothing(self):
        key = self.write("open.key", KEY_TEXT, 0o644)
        result = self.fleet(*self.run_args("--auth-key", str(key)))
        self.assertEqual(result.returncode, 2)
        self.assertEqual(result.stderr.strip(),
                         f"run: --auth-key {key}: mode 0644 lets group or others read it "
                         "(chmod 600 the file)")
        self.assertIsNone(self.recorded("sim"))


if __name__ == "__main__":
    unittest.main()

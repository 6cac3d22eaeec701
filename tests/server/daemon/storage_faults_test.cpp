// A running `insoled run` whose database stops taking writes: a real small file system filled to
// the last byte (the kernel's ENOSPC, not SQLite's page limit) and the database locked by another
// writer; a file system the kernel makes read-only under it (an ext4 error); and a database that
// is read-only when the daemon starts.
// Each time the daemon keeps running and classifying, says so once in its log (however many
// retries), shows it in the API's status ("storage"), answers the API at once (reading goes on in
// all three: WAL readers need no room, no write permission and no write lock; a store that cannot
// be read at all is 503, api_limits.an_unreadable_store_is_503), and, once the cause goes, writes
// everything it kept: the record equals that of the same replay without a fault, and the file
// passes integrity_check.
//
// The full file system needs root (CI runs as root): the test process takes a mount namespace of
// its own, so that its tmpfs vanishes with it whatever happens. Elsewhere it skips and says why.
#include <cctype>
#include <chrono>
#include <fstream>
#include <regex>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "core/recording/recording_writer.hpp"
#include "db/episode_store.hpp"
#include "tests/server/daemon/running_daemon.hpp"
#include "tests/server/daemon/stored_record.hpp"
#include "tests/server/http/http_test_support.hpp"
#include "tests/server/link/frame_script.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

// Root, in a mount namespace of this process's own (mounts made here are seen by its children and
// vanish with it); "" when done, else why not.
std::string private_mounts() {
  if (::geteuid() != 0) return "needs root for a file system of its own";
  if (::unshare(CLONE_NEWNS) != 0) return std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
    return std::string("mount --make-rprivate /: ") + std::strerror(errno);
  return {};
}

// The scripted day (3 s standing, 4 s walking, 2 s standing, 2 s off feet, ...) replayed at `speed`
// into `db_path`, with the server on a free port; `before`: a command that runs insoled.
std::vector<std::string> daemon_args(const std::string& rec, const std::string& db_path, double speed,
                                     std::vector<std::string> before = {}) {
  auto argv = test::insoled_argv({"run", "--set", "http.port=0", "--set", "source.kind=replay", "--set",
                                  "source.path=" + rec, "--set", "source.replay_speed=" + std::to_string(speed),
                                  "--set", "storage.database=" + db_path, "--set", "summaries.valid_min_coverage_h=0"});
  before.insert(before.end(), argv.begin(), argv.end());
  return before;
}

json storage_of(std::uint16_t port, const std::string& token, const std::string& wearer) {
  const auto r = test::get(port, "/api/v1/wearers/" + wearer + "/status", token);
  EXPECT_EQ(r.status, 200u) << r.body;
  return r.status == 200 ? json::parse(r.body).at("storage") : json::object();
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

constexpr const char* replay_start = "2026-12-06T08:00:00Z";
constexpr double replay_start_t_s = 1796544000;
constexpr double replay_s = 400;  // at speed 20: 20 s, room for a fault, its retries and the recovery

// The recording, and the record the same replay leaves without any fault (at full speed).
struct replay_case {
  std::string rec;
  test::stored_record reference;
};

replay_case make_replay(const test::temp_dir& dir) {
  replay_case c{dir.file("day.csv"), {}};
  core::write_recording(c.rec, test::scripted_recording(replay_s, replay_start));
  const auto ref_db = dir.file("reference.sqlite");
  test::child_process ref(daemon_args(c.rec, ref_db, 100));
  test::finish_replay(ref);
  c.reference = test::read_stored_record(ref_db, replay_start_t_s);
  EXPECT_GT(c.reference.episodes.size(), 50u);
  return c;
}

// The faulted run to the end of its replay and its stop; then its record against the reference.
void finish_and_compare(test::child_process& daemon, const std::string& db_path, const replay_case& c) {
  test::finish_replay(daemon);
  {
    db::store_options o;
    o.read_only = true;
    db::episode_store store(db_path, o);
    EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
  }
  test::expect_same_record(test::read_stored_record(db_path, replay_start_t_s), c.reference);
}

// A daemon replaying `c` into `db_path` (`before`: a command that runs it), its server's port, its
// wearer, once it has committed a few items.
struct started {
  test::child_process daemon;
  std::uint16_t port = 0;
  std::string wearer;
  started(const replay_case& c, const std::string& db_path, const std::string& token,
          std::vector<std::string> before = {})
      : daemon(daemon_args(c.rec, db_path, 20, std::move(before))) {
    port = test::dashboard_port(daemon);
    if (port == 0) return;
    wearer = test::first_wearer(port, token);
    EXPECT_TRUE(test::eventually([&] { return storage_of(port, token, wearer).value("committed", 0) > 10; }, 60s, 50ms))
        << daemon.err();
  }
};

// Waits until the running daemon's storage reads `state` and has made at least `attempts` failed
// attempts so far.
bool storage_reaches(std::uint16_t port, const std::string& token, const std::string& wearer, const std::string& state,
                     std::uint64_t attempts = 0) {
  return test::eventually(
      [&] {
        const auto s = storage_of(port, token, wearer);
        return s.value("state", "") == state && s.value("failed_attempts", std::uint64_t{0}) >= attempts;
      },
      60s, 100ms);
}

}  // namespace

TEST(storage_faults, a_full_file_system_is_said_once_and_every_kept_item_is_written_once_there_is_room) {
  if (const auto why = private_mounts(); !why.empty()) GTEST_SKIP() << why;
  test::temp_dir dir;
  const auto fs = dir.file("fs");
  ASSERT_EQ(::mkdir(fs.c_str(), 0700), 0);
  ASSERT_EQ(::mount("tmpfs", fs.c_str(), "tmpfs", 0, "size=8m"), 0) << std::strerror(errno);
  const auto db_path = fs + "/home.sqlite";
  const auto token = test::make_admin_token(db_path);
  const auto replay = make_replay(dir);

  started run(replay, db_path, token);
  ASSERT_NE(run.port, 0);
  auto& daemon = run.daemon;
  const auto port = run.port;
  const auto& wearer = run.wearer;

  // Every free byte taken by another file: the next transaction meets ENOSPC.
  const auto filler = fs + "/filler";
  {
    std::ofstream out(filler, std::ios::binary);
    const std::string block(16 * 1024, 'x');
    while (out.write(block.data(), static_cast<std::streamsize>(block.size())) && out.flush()) {
    }
  }
  ASSERT_TRUE(daemon.wait_for_stderr("[disk full]", 60s)) << daemon.err();
  ASSERT_TRUE(storage_reaches(port, token, wearer, "failing", 3)) << daemon.err();
  const auto s = storage_of(port, token, wearer);
  EXPECT_NE(s.value("last_error", "").find("[disk full]"), std::string::npos) << s.dump();
  EXPECT_GT(s.value("waiting", 0), 0) << s.dump();
  // Reading needs no room: the API answers from what is stored.
  EXPECT_EQ(test::get(port, "/api/v1/wearers/" + wearer + "/episodes?limit=5", token).status, 200u);
  EXPECT_EQ(count_of(daemon.err(), "cannot write"), 1u) << daemon.err();

  ASSERT_EQ(::unlink(filler.c_str()), 0);
  ASSERT_TRUE(daemon.wait_for_stderr("again after", 60s)) << daemon.err();
  ASSERT_TRUE(storage_reaches(port, token, wearer, "ok")) << daemon.err();
  EXPECT_EQ(storage_of(port, token, wearer).value("refused", -1), 0);
  finish_and_compare(daemon, db_path, replay);
  EXPECT_EQ(count_of(daemon.err(), "cannot write"), 1u) << daemon.err();
}

// Read-only while running cannot be made from outside on Linux: SQLite keeps (and reuses) its open
// descriptors, so a chmod is not seen, and a file system with files open for writing refuses a
// remount read-only. What an administrator can do is start the daemon on a read-only file: that
// is refused at once in one line, and the file is left as it was.
TEST(storage_faults, a_database_read_only_at_the_start_is_refused_in_one_line_and_left_as_it_was) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to run the daemon as another user (root writes anyway)";
  test::temp_dir dir;
  const auto home = dir.file("home");
  ASSERT_EQ(::mkdir(home.c_str(), 0755), 0);
  const auto db_path = home + "/home.sqlite";
  test::make_admin_token(db_path);
  ASSERT_EQ(::chmod(dir.path().c_str(), 0755), 0);
  ASSERT_EQ(::chown(home.c_str(), 65534, 65534), 0);
  ASSERT_EQ(::chown(db_path.c_str(), 65534, 65534), 0);
  ASSERT_EQ(::chmod(db_path.c_str(), 0444), 0);
  const auto before = test::run_process({"/usr/bin/sha256sum", db_path}).out;
  const auto r = test::run_process(
      {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", test::insoled_argv({})[0], "run",
       "--set", "http.port=0", "--set", "storage.database=" + db_path},
      {}, 60s);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "insoled run: cannot open or create storage.database: exec (" + db_path +
                       "): attempt to write a readonly database\n");
  EXPECT_EQ(test::run_process({"/usr/bin/sha256sum", db_path}).out, before);
}

// The kernel takes the file system away under the daemon: an ext4 error on a loop device mounted
// errors=remount-ro, the emergency read-only remount a failing disk causes
// (/sys/fs/ext4/DEV/trigger_fs_error makes one). Nothing brings the file back while the daemon
// runs (only fsck and a new mount do), so the promise is: it keeps classifying and serving, says
// it once per reason (the storage's and the learnt state's), the API answers from what is stored,
// its stop says that what it kept could not be written; and after fsck every episode committed
// before the error is in the file, unchanged, and the file passes integrity_check.
TEST(storage_faults, a_file_system_the_kernel_makes_read_only_is_said_once_reads_go_on_and_nothing_committed_is_lost) {
  if (const auto why = private_mounts(); !why.empty()) GTEST_SKIP() << why;
  if (::access("/usr/sbin/mkfs.ext4", X_OK) != 0 || ::access("/usr/sbin/e2fsck", X_OK) != 0)
    GTEST_SKIP() << "needs e2fsprogs (mkfs.ext4, e2fsck)";
  test::temp_dir dir;
  const auto image = dir.file("disk.img"), fs = dir.file("fs");
  ASSERT_EQ(::mkdir(fs.c_str(), 0700), 0);
  std::ofstream(image).flush();
  ASSERT_EQ(::truncate(image.c_str(), 32 << 20), 0);
  ASSERT_EQ(test::run_process({"/usr/sbin/mkfs.ext4", "-q", "-F", image}).exit_code, 0);
  const auto mount_image = [&] {
    const auto m = test::run_process({"/usr/bin/mount", "-o", "loop,errors=remount-ro", image, fs});
    return m.exit_code == 0 ? std::string() : m.err;
  };
  if (const auto err = mount_image(); !err.empty()) GTEST_SKIP() << "no loop mount here: " << err;
  auto source = test::run_process({"/usr/bin/findmnt", "-n", "-o", "SOURCE", fs}).out;  // "/dev/loop0\n"
  while (!source.empty() && std::isspace(static_cast<unsigned char>(source.back()))) source.pop_back();
  const auto device = source.substr(source.rfind('/') + 1);
  const auto db_path = fs + "/home.sqlite";
  const auto token = test::make_admin_token(db_path);
  const auto replay = make_replay(dir);
  started run(replay, db_path, token);
  ASSERT_NE(run.port, 0);
  auto& daemon = run.daemon;
  const auto before = test::read_stored_record(db_path, replay_start_t_s);
  ASSERT_GT(before.episodes.size(), 2u);

  std::ofstream("/sys/fs/ext4/" + device + "/trigger_fs_error") << "1" << std::flush;
  ASSERT_TRUE(storage_reaches(run.port, token, run.wearer, "failing", 3)) << daemon.err();
  ASSERT_TRUE(daemon.wait_for_stderr("cannot save the learnt state", 60s)) << daemon.err();
  // Reading needs no write: the API answers from what is stored.
  EXPECT_EQ(test::get(run.port, "/api/v1/wearers/" + run.wearer + "/episodes?limit=5", token).status, 200u);
  ASSERT_TRUE(storage_reaches(run.port, token, run.wearer, "failing", 6)) << daemon.err();
  // Once per reason: the first failed write meets the I/O error, the later ones the read-only file.
  EXPECT_LE(count_of(daemon.err(), "cannot write"), 2u) << daemon.err();
  EXPECT_LE(count_of(daemon.err(), "cannot save the learnt state"), 2u) << daemon.err();
  ASSERT_TRUE(daemon.wait_for_stderr("link: finished", 90s)) << daemon.err();
  daemon.signal(SIGINT);
  EXPECT_EQ(daemon.wait(30s), 1) << daemon.err();  // what it kept could not be written: said, exit 1
  EXPECT_NE(daemon.err().find("data was lost at the stop"), std::string::npos) << daemon.err();

  // The administrator's repair: unmount, fsck, mount again.
  ASSERT_EQ(test::run_process({"/usr/bin/umount", fs}).exit_code, 0);
  const auto fsck = test::run_process({"/usr/sbin/e2fsck", "-f", "-y", image});
  EXPECT_LE(fsck.exit_code, 1) << fsck.out << fsck.err;  // 0: clean, 1: errors corrected
  ASSERT_EQ(mount_image(), "");
  {
    db::store_options o;
    o.read_only = true;
    db::episode_store store(db_path, o);
    EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
  }
  const auto after = test::read_stored_record(db_path, replay_start_t_s);
  // Every episode committed before the error (the last one read may be the checkpoint of the
  // episode then in progress, which a later commit extends), unchanged.
  ASSERT_GE(after.episodes.size(), before.episodes.size() - 1);
  for (std::size_t i = 0; i + 1 < before.episodes.size(); ++i) {
    EXPECT_EQ(after.episodes[i].st, before.episodes[i].st) << i;
    EXPECT_EQ(after.episodes[i].start_t_s, before.episodes[i].start_t_s) << i;
    EXPECT_EQ(after.episodes[i].end_t_s, before.episodes[i].end_t_s) << i;
    EXPECT_EQ(after.episodes[i].steps, before.episodes[i].steps) << i;
  }
  EXPECT_EQ(test::run_process({"/usr/bin/umount", fs}).exit_code, 0);
}

TEST(storage_faults, a_database_locked_by_another_writer_is_said_once_reads_go_on_and_the_daemon_catches_up) {
  test::temp_dir dir;
  const auto db_path = dir.file("home.sqlite");
  const auto token = test::make_admin_token(db_path);
  const auto replay = make_replay(dir);
  started run(replay, db_path, token);
  ASSERT_NE(run.port, 0);
  auto& daemon = run.daemon;
  const auto port = run.port;
  const auto& wearer = run.wearer;

  // Another program (a backup, the sqlite3 shell) holds the write lock.
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(db_path.c_str(), &holder), SQLITE_OK);
  sqlite3_busy_timeout(holder, 5000);
  ASSERT_EQ(sqlite3_exec(holder, "BEGIN IMMEDIATE;", nullptr, nullptr, nullptr), SQLITE_OK);
  ASSERT_TRUE(daemon.wait_for_stderr("[locked", 60s)) << daemon.err();
  ASSERT_TRUE(storage_reaches(port, token, wearer, "failing", 3)) << daemon.err();
  EXPECT_EQ(test::get(port, "/api/v1/wearers/" + wearer + "/episodes?limit=5", token).status, 200u);
  EXPECT_EQ(count_of(daemon.err(), "cannot write"), 1u) << daemon.err();

  sqlite3_exec(holder, "COMMIT;", nullptr, nullptr, nullptr);
  sqlite3_close(holder);
  ASSERT_TRUE(daemon.wait_for_stderr("again after", 60s)) << daemon.err();
  ASSERT_TRUE(storage_reaches(port, token, wearer, "ok")) << daemon.err();
  finish_and_compare(daemon, db_path, replay);
  EXPECT_EQ(count_of(daemon.err(), "cannot write"), 1u) << daemon.err();
}

// What the `phigs` command reads and writes (issue 10): numeric options, output files (atomic
// replacement, links, special files, modes, failures, stale temporaries), archive locks,
// standard output errors, input limits and --no-files. What needs a process of its own (a full
// standard output, a file size limit, SIGKILL, a second process holding a lock) runs the real
// binary.
#include "cli_test_support.hpp"

#include <phigs/files/file_lock.hpp>
#include <phigs/files/markup_text.hpp>
#include <phigs/script/archive.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/script/source.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <random>
#include <set>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

using namespace phigs::cli;
using namespace phigs::cli::test;

namespace {

/// How the real binary is run: where its standard streams go, and an optional file size limit
/// (RLIMIT_FSIZE: a write past it fails with EFBIG, as on a full disk).
struct Spawn {
  std::vector<std::string> args;
  std::string out = "/dev/null";
  std::string err = "/dev/null";
  rlim_t maxFileSize = RLIM_INFINITY;
};

pid_t start(const Spawn& s) {
  std::vector<std::string> words{PHIGS_BINARY};
  words.insert(words.end(), s.args.begin(), s.args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(s.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(s.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0) ::_exit(126);
    if (s.maxFileSize != RLIM_INFINITY) {
      ::signal(SIGXFSZ, SIG_IGN);  // kept across exec: the write fails instead of killing
      const rlimit limit{s.maxFileSize, s.maxFileSize};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// The exit code, or 128 + the signal that ended it.
int finish(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int runPhigs(const Spawn& s) { return finish(start(s)); }

/// The names in a directory, sorted.
std::vector<std::string> names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) out.push_back(entry.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

unsigned mode(const std::string& path) { return static_cast<unsigned>(fs::status(path).permissions()); }

/// A program that opens an archive file and posts a structure (so trace and bench have work).
std::string opensArchive(const std::string& archive) {
  return "OPEN ARCHIVE FILE (1, \"" + archive +
         "\")\nOPEN STRUCTURE (1)\nLABEL (1)\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n";
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

// ---- 3. Numbers on the command line

TEST(NumericOptions, RefuseNanInfinitiesNegativeAndAbsurdValuesWithTheUsageCode) {
  Scratch scratch;
  const std::string program = source("structures/car.phs");
  const std::string golden = scratch.write("car.trace", "");
  const std::vector<std::string> workstations{"nan", "inf", "-inf", "-1", "2147483648", "1e3", "1.5", ""};
  const std::vector<std::string> rows{"nan", "-nan", "inf", "-1", "0", "10000001", "1e6", "99999999999999999999"};
  struct Case {
    std::vector<std::string> command;
    std::string option;
    std::vector<std::string> bad;
  };
  std::vector<Case> cases{
      {{"bench", program}, "--max-elements", {"nan", "NAN", "inf", "-inf", "-1", "0", "1e999", "1e13"}},
      {{"bench", program}, "--repeat", {"nan", "inf", "-1", "0", "1.5", "1000001", "99999999999999999999"}},
      {{"bench", program}, "--workstation", workstations},
      {{"trace", program}, "--max-rows", rows},
      {{"trace", program}, "--workstation", workstations},
      {{"check", program, "--expect-trace", golden}, "--max-rows", rows},
      {{"check", program, "--expect-trace", golden}, "--workstation", workstations},
  };
#ifdef PHIGS_TEST_WITH_VTK
  cases.push_back({{"render", program, "-o", (scratch.dir / "car.png").string()}, "--workstation", workstations});
  cases.push_back({{"view", program}, "--workstation", workstations});
#endif
  for (const Case& c : cases)
    for (const std::string& value : c.bad) {
      const Result r = phigsCommand(c.command + std::vector<std::string>{c.option, value});
      EXPECT_EQ(r.code, exitUsage) << c.command[0] << ' ' << c.option << ' ' << value;
      EXPECT_NE(r.err.find(c.option + ": must be "), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("not '" + value + "'"), std::string::npos) << r.err;
    }
  EXPECT_EQ(
      phigsCommand({"bench", program, "--max-elements", "nan"}).err,
      "--max-elements: must be a number from 1 to 1000000000000, not 'nan'\nRun with --help for more information.\n");
  EXPECT_EQ(phigsCommand({"trace", program, "--max-rows", "-1"}).err,
            "--max-rows: must be a whole number from 1 to 10000000, not '-1'\nRun with --help for more information.\n");
  // In range, the options still work.
  EXPECT_EQ(phigsCommand({"bench", program, "--max-elements", "1e4", "--repeat", "1", "--workstation", "1"}).code,
            exitSuccess);
  EXPECT_EQ(phigsCommand({"trace", program, "--max-rows", "3", "--workstation", "1"}).code, exitSuccess);
}

#ifdef PHIGS_TEST_WITH_VTK
TEST(NumericOptions, SizeRefusesNanInfinitiesNegativeAndAbsurdValues) {
  const std::vector<std::vector<std::string>> commands{{"render", source("structures/car.phs"), "-o", "unused.png"},
                                                       {"view", source("structures/car.phs")}};
  for (const auto& command : commands)
    for (const std::string size :
         {"nanxnan", "infx100", "-1x100", "100x-1", "0x100", "8193x100", "1e3x1e3", "99999999999x1"}) {
      const Result r = phigsCommand(command + std::vector<std::string>{"--size", size});
      EXPECT_EQ(r.code, exitUsage) << command[0] << ' ' << size;
      EXPECT_EQ(r.err, "phigs: error: --size must be WIDTHxHEIGHT with 1 to 8192 pixels each, not '" + size + "'\n");
    }
}
#endif

// ---- 4. Output files

TEST(MarkupText, EscapesEntitiesControlsAndBrokenUtf8) {
  using phigs::files::xmlText;
  EXPECT_EQ(xmlText("plain text"), "plain text");
  EXPECT_EQ(xmlText("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
  EXPECT_EQ(xmlText("tab\tnew\nline\x01"), "tab new line ");  // XML 1.0 holds no C0 controls as written here
  EXPECT_EQ(xmlText("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
  // A stray byte, a cut sequence, an overlong form, a surrogate, beyond U+10FFFF: each bad byte is U+FFFD.
  EXPECT_EQ(xmlText("\xff"), "\xef\xbf\xbd");
  EXPECT_EQ(xmlText("x\xc3"), "x\xef\xbf\xbd");
  EXPECT_EQ(xmlText("\xe0\x80\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(xmlText("\xed\xa0\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(xmlText("\xf4\x90\x80\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(xmlText(std::string("a\0b", 3)), "a b");
}

TEST(OutputFiles, AReplacedFileKeepsItsMode) {
  Scratch scratch;
  const std::string archive = scratch.write("out.phs", "old");
  fs::permissions(archive, fs::perms::owner_read | fs::perms::owner_write);
  ASSERT_EQ(phigsCommand({"archive", source("structures/car.phs"), "-o", archive}).code, exitSuccess);
  EXPECT_EQ(mode(archive), 0600u);
  EXPECT_EQ(Scratch::read(archive), phigsCommand({"archive", source("structures/car.phs"), "-o", "-"}).out);
  const std::string golden = scratch.write("car.trace", "stale");
  fs::permissions(golden, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  ASSERT_EQ(phigsCommand({"check", source("structures/car.phs"), "--expect-trace", golden, "--update"}).code,
            exitSuccess);
  EXPECT_EQ(mode(golden), 0640u);
  EXPECT_EQ(names(scratch.dir), (std::vector<std::string>{"car.trace", "out.phs"}));
}

TEST(OutputFiles, AReplacedFileKeepsItsOwnerWhereTheOsAllowsIt) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root may give a file to another user";
  Scratch scratch;
  const std::string archive = scratch.write("out.phs", "old");
  ASSERT_EQ(::chown(archive.c_str(), 12345, 54321), 0);
  ASSERT_EQ(phigsCommand({"archive", source("structures/car.phs"), "-o", archive}).code, exitSuccess);
  struct stat st {};
  ASSERT_EQ(::stat(archive.c_str(), &st), 0);
  EXPECT_EQ(st.st_uid, 12345u);
  EXPECT_EQ(st.st_gid, 54321u);
  EXPECT_NE(Scratch::read(archive), "old");
}

TEST(OutputFiles, ALinkIsFollowedItsTargetReplacedAndTheLinkKept) {
  Scratch scratch;
  const std::string real = scratch.write("real.phs", "old");
  fs::create_symlink("real.phs", scratch.dir / "link.phs");  // relative, as ln -s makes them
  fs::create_symlink("new.phs", scratch.dir / "dangling.phs");
  const std::string expected = phigsCommand({"archive", source("structures/car.phs"), "-o", "-"}).out;
  ASSERT_EQ(phigsCommand({"archive", source("structures/car.phs"), "-o", (scratch.dir / "link.phs").string()}).code,
            exitSuccess);
  ASSERT_EQ(phigsCommand({"archive", source("structures/car.phs"), "-o", (scratch.dir / "dangling.phs").string()}).code,
            exitSuccess);
  EXPECT_TRUE(fs::is_symlink(scratch.dir / "link.phs"));
  EXPECT_TRUE(fs::is_symlink(scratch.dir / "dangling.phs"));
  EXPECT_EQ(Scratch::read(real), expected);
  EXPECT_EQ(Scratch::read((scratch.dir / "new.phs").string()), expected);
  EXPECT_EQ(names(scratch.dir), (std::vector<std::string>{"dangling.phs", "link.phs", "new.phs", "real.phs"}));
}

TEST(OutputFiles, SpecialFilesAreWrittenDirectlyAndStaySpecial) {
  EXPECT_EQ(phigsCommand({"archive", source("structures/car.phs"), "-o", "/dev/null"}).code, exitSuccess);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));  // not renamed over (as root it could be)
  const Result full = phigsCommand({"archive", source("structures/car.phs"), "-o", "/dev/full"});
  EXPECT_EQ(full.code, exitIoError);
  EXPECT_EQ(full.err, "phigs: error: cannot write '/dev/full': No space left on device\n");
  Scratch scratch;
  const std::string fifo = (scratch.dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = Scratch::read(fifo); });
  const Result r = phigsCommand({"archive", source("structures/car.phs"), "-o", fifo});
  reader.join();
  EXPECT_EQ(r.code, exitSuccess) << r.err;
  EXPECT_EQ(received, phigsCommand({"archive", source("structures/car.phs"), "-o", "-"}).out);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(names(scratch.dir), std::vector<std::string>{"fifo"});
}

TEST(OutputFiles, AReadOnlyFileIsRefusedEvenForRoot) {
  Scratch scratch;
  const std::string archive = scratch.write("out.phs", "old");
  const std::string golden = scratch.write("car.trace", "stale");
  fs::permissions(archive, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(golden, fs::perms::owner_read);
  const Result a = phigsCommand({"archive", source("structures/car.phs"), "-o", archive});
  EXPECT_EQ(a.code, exitIoError);
  EXPECT_EQ(a.err, "phigs: error: cannot write '" + archive + "': Permission denied (the file is read-only)\n");
  const Result c = phigsCommand({"check", source("structures/car.phs"), "--expect-trace", golden, "--update"});
  EXPECT_EQ(c.code, exitIoError);
  EXPECT_EQ(c.err, "phigs: error: cannot write '" + golden + "': Permission denied (the file is read-only)\n");
  EXPECT_EQ(Scratch::read(archive), "old");
  EXPECT_EQ(Scratch::read(golden), "stale");
  EXPECT_EQ(names(scratch.dir), (std::vector<std::string>{"car.trace", "out.phs"}));
}

TEST(OutputFiles, AFailedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  Scratch scratch;
  const std::string archive = scratch.write("out.phs", "old");
  const std::string golden = scratch.write("body.trace", "stale");
  Spawn s;
  s.maxFileSize = 4096;  // the human body's archive and trace are larger
  s.err = (scratch.dir / "err").string();
  s.args = {"archive", source("structures/human_body.phs"), "-o", archive};
  EXPECT_EQ(runPhigs(s), exitIoError);
  EXPECT_EQ(Scratch::read(s.err), "phigs: error: cannot write '" + archive + "': File too large\n");
  s.args = {"check", source("structures/human_body.phs"), "--expect-trace", golden, "--update"};
  EXPECT_EQ(runPhigs(s), exitIoError);
  EXPECT_EQ(Scratch::read(s.err), "phigs: error: cannot write '" + golden + "': File too large\n");
  EXPECT_EQ(Scratch::read(archive), "old");
  EXPECT_EQ(Scratch::read(golden), "stale");
  EXPECT_EQ(names(scratch.dir), (std::vector<std::string>{"body.trace", "err", "out.phs"}));
}

TEST(OutputFiles, TemporariesOfDeadWritersAreRemovedByTheNextWriter) {
  Scratch scratch;
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_EQ(finish(dead), 0);  // reaped: no process has this id now
  const std::string stale = scratch.write("out.phs.tmp-" + std::to_string(dead) + "-0", "half an archive");
  const std::string old = scratch.write("out.phs.tmp-" + std::to_string(dead), "older phigs's name");
  const std::string live = scratch.write("out.phs.tmp-" + std::to_string(::getpid()) + "-3", "a writer at work");
  const std::string other = scratch.write("other.phs.tmp-" + std::to_string(dead) + "-0", "another target's");
  Spawn s;
  s.args = {"archive", source("structures/car.phs"), "-o", (scratch.dir / "out.phs").string()};
  ASSERT_EQ(runPhigs(s), exitSuccess);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(old));
  EXPECT_TRUE(fs::exists(live));   // this test process still runs
  EXPECT_TRUE(fs::exists(other));  // only the target's own temporaries
}

// ---- 4. Archive locks

TEST(ArchiveLocks, AnArchiveOpenInAnotherProcessIsRefusedUntilItIsClosed) {
  Scratch scratch;
  const std::string archive = (scratch.dir / "a.phs").string();
  // The other process: a session that opens the archive, says so through a pipe and waits.
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    phigs::Phigs session;
    std::ostringstream sink;
    phigs::script::Interpreter interpreter(session, {}, {}, sink, sink);
    const phigs::script::SourceFile file{"holder.phs", "OPEN ARCHIVE FILE (1, \"" + archive + "\")\n"};
    interpreter.run(phigs::script::parse(file));
    const char opened = interpreter.archives().size() == 1 ? 'y' : 'n';
    (void)!::write(ready[1], &opened, 1);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char opened = 0;
  EXPECT_EQ(::read(ready[0], &opened, 1), 1);
  ::close(ready[0]);
  EXPECT_EQ(opened, 'y');
  const std::string opener = scratch.write("opener.phs", "OPEN ARCHIVE FILE (1, \"" + archive + "\")\n");
  const Result r = phigsCommand({"run", opener});
  EXPECT_EQ(r.err,
            opener + ":1:1: error 400 in OPEN ARCHIVE FILE: Ignoring function, the archive file cannot be opened\n  '" +
                archive + "': locked by another process/session (it holds '" + archive + ".lock')\n");
  const Result a = phigsCommand({"archive", source("structures/car.phs"), "-o", archive});
  EXPECT_EQ(a.code, exitIoError);
  EXPECT_EQ(a.err, "phigs: error: cannot write '" + archive + "': locked by another process/session (it holds '" +
                       archive + ".lock')\n");
  ::kill(pid, SIGKILL);
  EXPECT_EQ(finish(pid), 128 + SIGKILL);
  // The killed holder's lock died with it; its empty lock file is removed by the next session.
  const Result again = phigsCommand({"run", opener});
  EXPECT_EQ(again.err, "");
  EXPECT_EQ(names(scratch.dir), (std::vector<std::string>{"a.phs", "opener.phs"}));
}

TEST(ArchiveLocks, ArchiveCommandRefusesAFileASessionHasOpen) {
  Scratch scratch;
  const std::string archive = (scratch.dir / "a.phs").string();
  std::string error;
  {
    const phigs::files::FileLock lock = phigs::files::FileLock::acquire(archive, error);
    ASSERT_TRUE(lock.held()) << error;
    const Result r = phigsCommand({"archive", source("structures/car.phs"), "-o", archive});
    EXPECT_EQ(r.code, exitIoError);
    EXPECT_NE(r.err.find("locked by another process/session"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(archive));
  }
  EXPECT_EQ(phigsCommand({"archive", source("structures/car.phs"), "-o", archive}).code, exitSuccess);
  EXPECT_EQ(names(scratch.dir), std::vector<std::string>{"a.phs"});  // no lock file left behind
}

// ---- 5. Standard output

TEST(StandardOutput, AWriteErrorExits5WithTheReason) {
  Scratch scratch;
  Spawn s;
  s.out = "/dev/full";
  s.err = (scratch.dir / "err").string();
  const std::string message = "phigs: error: cannot write standard output: No space left on device\n";
  s.args = {"trace", source("structures/example_19_1.phs"), "--symbolic"};
  EXPECT_EQ(runPhigs(s), exitIoError);
  EXPECT_EQ(Scratch::read(s.err), message);
  // Larger than the output buffer: the failing write happens long before the end.
  const std::string many = scratch.write(
      "many.phs", "OPEN STRUCTURE (1)\nFOR i = 1 TO 5000\nLABEL (i)\nEND FOR\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  s.args = {"trace", many, "--format", "csv"};
  EXPECT_EQ(runPhigs(s), exitIoError);
  EXPECT_EQ(Scratch::read(s.err), message);
  s.args = {"archive", source("structures/car.phs"), "-o", "-"};
  EXPECT_EQ(runPhigs(s), exitIoError);
  EXPECT_EQ(Scratch::read(s.err), message);
  s.args = {"--help"};
  EXPECT_EQ(runPhigs(s), exitIoError);
  EXPECT_EQ(Scratch::read(s.err), message);
  const std::string golden = scratch.write("wrong.trace", "not the trace\n");
  s.args = {"check", source("structures/example_19_1.phs"), "--symbolic", "--expect-trace", golden};
  EXPECT_EQ(runPhigs(s), exitIoError);  // the diff is lost: not just a mismatch
  // An earlier failure keeps its own code (here a strict PHIGS error after an inquiry printed).
  const std::string strict = scratch.write("strict.phs", "INQUIRE STRUCTURE IDENTIFIERS\nCLOSE STRUCTURE\n");
  s.args = {"run", strict, "--strict"};
  EXPECT_EQ(runPhigs(s), exitPhigsError);
  EXPECT_NE(Scratch::read(s.err).find(message), std::string::npos) << Scratch::read(s.err);
  s.out = "/dev/null";
  s.args = {"trace", source("structures/example_19_1.phs"), "--symbolic"};
  EXPECT_EQ(runPhigs(s), exitSuccess);
  EXPECT_EQ(Scratch::read(s.err), "");
}

// ---- 6. Limits that match

TEST(InputLimits, AnArchiveOrGoldenTheReaderWouldRefuseIsNotWritten) {
  Scratch scratch;
  // 1100 TEXT elements of 64 KiB: an archive of some 70 MiB from a 64 KiB program.
  const std::string program =
      scratch.write("big.phs", "OPEN STRUCTURE (1)\nFOR i = 1 TO 1100\nTEXT ((0, 0), \"" + std::string(65536, 'x') +
                                   "\")\nEND FOR\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const std::string archive = scratch.write("out.phs", "old");
  const Result r = phigsCommand({"archive", program, "-o", archive});
  EXPECT_EQ(r.code, exitIoError);
  EXPECT_EQ(r.err,
            "phigs: error: cannot write '" + archive +
                "': it would be larger than the limit of 64 MiB of files phigs reads back; nothing was written\n");
  EXPECT_EQ(Scratch::read(archive), "old");
  // Its trace has 1100 rows that quote the text: a golden check could not read back either.
  const std::string golden = scratch.write("big.csv", "stale");
  const Result c = phigsCommand({"check", program, "--expect-trace", golden, "--update"});
  EXPECT_EQ(c.code, exitIoError);
  EXPECT_EQ(c.err,
            "phigs: error: cannot write '" + golden +
                "': it would be larger than the limit of 64 MiB of files phigs reads back; nothing was written\n");
  EXPECT_EQ(Scratch::read(golden), "stale");
  EXPECT_EQ(names(scratch.dir), (std::vector<std::string>{"big.csv", "big.phs", "out.phs"}));
}

TEST(InputLimits, GoldenTracesAreBoundedAndADirectoryIsAFileError) {
  Scratch scratch;
  const std::string program = source("structures/example_19_1.phs");
  const Result dir = phigsCommand({"check", program, "--symbolic", "--expect-trace", scratch.dir.string()});
  EXPECT_EQ(dir.code, exitIoError);
  EXPECT_EQ(dir.err, "phigs: error: cannot read '" + scratch.dir.string() + "': Is a directory\n");
  const Result zero = phigsCommand({"check", program, "--symbolic", "--expect-trace", "/dev/zero"});
  EXPECT_EQ(zero.code, exitIoError);
  EXPECT_EQ(zero.err, "phigs: error: cannot read '/dev/zero': it is larger than the limit of 64 MiB\n");
  const std::string sparse = scratch.write("huge.trace", "");
  fs::resize_file(sparse, 100u * 1024 * 1024);  // refused from its size, without reading it
  const Result huge = phigsCommand({"check", program, "--symbolic", "--expect-trace", sparse});
  EXPECT_EQ(huge.code, exitIoError);
  EXPECT_EQ(huge.err, "phigs: error: cannot read '" + sparse + "': it is larger than the limit of 64 MiB\n");
  const Result dirProgram = phigsCommand({"run", scratch.dir.string()});
  EXPECT_EQ(dirProgram.code, exitIoError);
  EXPECT_EQ(dirProgram.err, "phigs: error: cannot read '" + scratch.dir.string() + "': Is a directory\n");
}

// ---- 9. Untrusted programs

TEST(NoFiles, EveryCommandThatRunsProgramsRefusesOpenArchiveFileAndCreatesNoFile) {
  Scratch scratch;
  const std::string archive = (scratch.dir / "a.phs").string();
  const std::string program = scratch.write("opens.phs", opensArchive(archive));
  const std::string golden = scratch.write("golden.trace", "");
  const std::string refusal = program +
                              ":1:1: error 400 in OPEN ARCHIVE FILE: Ignoring function, the archive file cannot be "
                              "opened\n  archive files are turned off (--no-files)\n";
  const std::vector<std::vector<std::string>> commands{
      {"run", program},
      {"trace", program},
      {"check", program, "--expect-trace", golden},
      {"archive", program, "-o", (scratch.dir / "out.phs").string()},
      {"bench", program, "--repeat", "1"},
  };
  for (const auto& command : commands) {
    const Result r = phigsCommand(command + std::vector<std::string>{"--no-files"});
    EXPECT_TRUE(r.code == exitSuccess || r.code == exitCheckMismatch) << command[0] << ": " << r.err;
    EXPECT_NE(r.err.find(refusal), std::string::npos) << command[0] << ": " << r.err;
    EXPECT_FALSE(fs::exists(archive)) << command[0];
    EXPECT_FALSE(fs::exists(archive + ".lock")) << command[0];
  }
  // The command line's own output is still written; without --no-files the program opens its archive.
  EXPECT_EQ(names(scratch.dir), (std::vector<std::string>{"golden.trace", "opens.phs", "out.phs"}));
  EXPECT_EQ(phigsCommand({"run", program}).err, "");
  EXPECT_TRUE(fs::exists(archive));
  // A workstation connection may name a file to write too; a size alone names none.
  const std::string png = (scratch.dir / "out.png").string();
  const std::string workstations =
      scratch.write("workstations.phs", "OPEN WORKSTATION (2, \"trace\", \"" + png +
                                            "@10x10\")\nOPEN WORKSTATION (3, \"trace\", \"@10x10\")\n"
                                            "INQUIRE OPEN WORKSTATIONS\n");
  const Result r = phigsCommand({"run", workstations, "--no-files"});
  EXPECT_EQ(r.err, workstations +
                       ":1:1: error 55 in OPEN WORKSTATION: Ignoring function, the specified workstation cannot "
                       "be opened\n  a connection that names a file is turned off (--no-files)\n");
  EXPECT_EQ(r.out, "OPEN WORKSTATIONS: 3\n");
}

// ---- 4. The kill test: a writer SIGKILLed anywhere leaves a complete archive

TEST(ArchiveFiles, AWriterKilledAtRandomPointsLeavesTheOldOrTheNewArchiveNeverATornOne) {
  Scratch scratch;
  const fs::path archiveDir = scratch.dir / "archive";
  fs::create_directories(archiveDir);
  const std::string archive = (archiveDir / "a.phs").string();
  std::mt19937 random(20251215);
  std::uniform_int_distribution<int> delay(0, 150);  // milliseconds after the writer's first write
  // Every write renames a new file (a new inode) over the archive.
  const auto inode = [&archive] {
    struct stat st {};
    return ::stat(archive.c_str(), &st) == 0 ? st.st_ino : ino_t{0};
  };
  constexpr int kills = 30;
  int midWrite = 0, reads = 0, lost = 0;
  std::set<int> before;
  for (int child = 0; child < kills; ++child) {
    // Child k archives structures 1000k+1, 1000k+2, ... one ARCHIVE per structure, so the
    // file grows with every write and holds everything earlier children archived.
    const int first = 1000 * child + 1;
    std::string text = "OPEN ARCHIVE FILE (1, \"" + archive + "\")\nFOR i = " + std::to_string(first) + " TO " +
                       std::to_string(first + 999) + "\nOPEN STRUCTURE (i)\nLABEL (i)\nPOLYLINE 3 (";
    for (int p = 0; p < 20; ++p) text += std::string(p ? ", " : "") + "(i, " + std::to_string(p) + ", 0.125)";
    text += ")\nCLOSE STRUCTURE\nARCHIVE STRUCTURES (1, (i))\nEND FOR\n";
    Spawn s;
    s.args = {"run", scratch.write("writer" + std::to_string(child) + ".phs", text)};
    const ino_t previous = inode();
    const pid_t pid = start(s);
    // Killed at a random point once it writes (a slow start, as under the sanitizers, must not
    // make every kill land before the first write).
    int status = 0;
    while (inode() == previous) {
      ASSERT_EQ(::waitpid(pid, &status, WNOHANG), 0) << "the writer ended before its first write";
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay(random)));
    ::kill(pid, SIGKILL);
    ASSERT_EQ(finish(pid), 128 + SIGKILL) << "the writer ended before it was killed: raise its loop";
    // Its first write removed the temporaries of the writers killed before it.
    const std::string own = ".tmp-" + std::to_string(pid) + "-";
    for (const std::string& name : names(archiveDir))
      if (name.find(".tmp-") != std::string::npos) {
        EXPECT_NE(name.find(own), std::string::npos) << name;
        ++midWrite;
      }
    phigs::script::SourceFile file{archive, Scratch::read(archive)};
    ++reads;
    phigs::ArchivedStructures structures;
    try {
      structures = phigs::script::readArchive(file);
    } catch (const phigs::script::ScriptError& e) {
      FAIL() << "after kill " << child + 1 << ": " << e.diagnostic();
    }
    std::set<int> now;
    for (const auto& [id, elements] : structures) {
      now.insert(phigs::toInt(id));
      ASSERT_EQ(elements.size(), 2u) << phigs::toInt(id);
      EXPECT_TRUE(elements[0] == phigs::Element{phigs::Label{static_cast<int>(phigs::toInt(id))}}) << phigs::toInt(id);
    }
    for (int id : before) lost += !now.contains(id);
    // Each child's structures are a prefix of its loop: no write is missing in the middle.
    for (int id : now) EXPECT_TRUE(id % 1000 == 1 || now.contains(id - 1)) << id;
    before = now;
  }
  // One more writer, not killed: it removes the killed ones' temporaries and leaves no lock file.
  Spawn last;
  last.args = {"run", scratch.write("last.phs", "OPEN ARCHIVE FILE (1, \"" + archive +
                                                    "\")\nOPEN STRUCTURE (999999)\nCLOSE STRUCTURE\n"
                                                    "ARCHIVE STRUCTURES (1, (999999))\nCLOSE ARCHIVE FILE (1)\n")};
  ASSERT_EQ(runPhigs(last), exitSuccess);
  EXPECT_EQ(names(archiveDir), std::vector<std::string>{"a.phs"});
  EXPECT_EQ(lost, 0);
  EXPECT_GT(reads, 0);
  std::printf(
      "kill test: %d kills, %d with a temporary file left (killed mid-write), %d archives read back, "
      "%zu structures at the end, %d lost\n",
      kills, midWrite, reads, before.size(), lost);
  RecordProperty("kills", kills);
  RecordProperty("mid_write", midWrite);
  RecordProperty("reads", reads);
  RecordProperty("lost", lost);
}

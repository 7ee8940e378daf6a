// Atomic outputs (oracle/contract.hpp): a completed write replaces the target in one rename;
// a failed one leaves neither the target nor a temporary behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/reference/errors.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {
namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

TEST(AtomicFile, WritesAndReplaces) {
  const fs::path dir = test::make_temp_dir("atomic");
  write_file_atomic(dir / "a.json", "first");
  write_file_atomic(dir / "a.json", "second");
  EXPECT_EQ(test::read_text(dir / "a.json"), "second");
  EXPECT_EQ(entries(dir), 1u) << "no temporary left behind";
  fs::remove_all(dir);
}

TEST(AtomicFile, FailureLeavesNothing) {
  const fs::path dir = test::make_temp_dir("atomic");
  try {
    write_file_atomic(dir / "missing-subdir" / "a.json", "x");
    ADD_FAILURE() << "expected an io_error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), "io_error");
  }
  // Renaming over a directory fails: the temporary must be cleaned up and the target kept.
  fs::create_directory(dir / "target");
  EXPECT_THROW(write_file_atomic(dir / "target", "x"), InputError);
  EXPECT_TRUE(fs::is_directory(dir / "target"));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(StagedDirectory, UncommittedRunLeavesNothing) {
  const fs::path dir = test::make_temp_dir("staged");
  try {
    StagedDirectory out(dir / "run");
    write_file_atomic(out.staging() / "trace.csv", "k\n0\n");
    throw std::runtime_error("simulated failure half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(dir / "run"));
  EXPECT_EQ(entries(dir), 0u);
  fs::remove_all(dir);
}

TEST(StagedDirectory, CommitReplacesAnOldOutputOfImsmc) {
  const fs::path dir = test::make_temp_dir("staged");
  {
    StagedDirectory first(dir / "run");
    test::write_text((first.staging() / "stale.txt").string(), "old");
    first.commit();
  }
  ASSERT_TRUE(written_by_imsmc(dir / "run"));
  {
    StagedDirectory out(dir / "run");
    write_file_atomic(out.staging() / "summary.json", "{}");
    out.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "run" / "stale.txt"));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(StagedDirectory, ADirectoryImsmcDidNotWriteIsRefusedUnlessForced) {
  const fs::path dir = test::make_temp_dir("staged");
  fs::create_directory(dir / "mine");
  test::write_text((dir / "mine" / "notes.txt").string(), "keep");
  EXPECT_THROW(StagedDirectory(dir / "mine"), InputError);
  EXPECT_EQ(test::read_text((dir / "mine" / "notes.txt").string()), "keep");
  EXPECT_EQ(entries(dir), 1u) << "no staging directory left behind";
  {
    StagedDirectory forced(dir / "mine", /*force=*/true);
    forced.commit();
  }
  EXPECT_FALSE(fs::exists(dir / "mine" / "notes.txt"));
  EXPECT_TRUE(written_by_imsmc(dir / "mine"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imsmc::oracle

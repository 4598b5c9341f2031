// The library's file I/O (issue 16, items 3 and 4): rvk_ball_table_save_file writes through a
// unique temporary (never through a planted "<path>.tmp" or symlink, never removing a file it
// did not create, concurrent saves all succeeding); rvk_ball_table_load_file reads regular
// files only and never blocks (a FIFO is refused at once).
#include <gtest/gtest.h>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/isa.h"

namespace {

struct Table {
  rvk_ball_table* t = nullptr;
  Table() { EXPECT_EQ(rvk_ball_table_create(&t), RVK_OK); }
  ~Table() { rvk_ball_table_destroy(t); }
};

// A fresh empty directory under the test temp dir, removed (with its files) at the end.
struct TempDir {
  std::string path;
  TempDir() {
    std::string tmpl = ::testing::TempDir() + "rvk_file_io_XXXXXX";
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    EXPECT_NE(mkdtemp(buf.data()), nullptr);
    path = buf.data();
  }
  ~TempDir() {
    for (const std::string& f : files()) ::unlink((path + "/" + f).c_str());
    ::rmdir(path.c_str());
  }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    if (DIR* d = opendir(path.c_str())) {
      while (dirent* e = readdir(d))
        if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) out.push_back(e->d_name);
      closedir(d);
    }
    return out;
  }
};

std::string read_all(const std::string& path) {
  std::string s;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
  }
  return s;
}

void write_all(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

TEST(TableFileIo, PlantedTmpSymlinkIsNotFollowed) {
  TempDir dir;
  Table t;
  ASSERT_EQ(rvk_ball_table_insert(t.t, 77), RVK_OK);
  const std::string victim = dir.path + "/victim", path = dir.path + "/table.bin";
  write_all(victim, "precious");
  ASSERT_EQ(::symlink(victim.c_str(), (path + ".tmp").c_str()), 0);
  ASSERT_EQ(rvk_ball_table_save_file(t.t, path.c_str()), RVK_OK);
  EXPECT_TRUE(read_all(victim) == "precious");  // the symlink's target was not written
  EXPECT_EQ(read_all(path).size(), static_cast<size_t>(RVK_BALL_TABLE_BYTES));
  struct stat st;
  EXPECT_EQ(::lstat((path + ".tmp").c_str(), &st), 0);  // the planted link is left alone
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  Table u;
  ASSERT_EQ(rvk_ball_table_load_file(u.t, path.c_str()), RVK_OK);
  int32_t found = 0;
  ASSERT_EQ(rvk_ball_table_contains(u.t, 77, &found), RVK_OK);
  EXPECT_EQ(found, 1);
  // Only the table, the victim and the planted link: no temporary left behind.
  EXPECT_EQ(dir.files().size(), 3u);
}

TEST(TableFileIo, FailedSaveRemovesNoFileItDidNotCreate) {
  TempDir dir;
  Table t;
  // The rename fails (the target is a directory): an existing "<path>.tmp" must survive.
  const std::string target = dir.path + "/adir";
  ASSERT_EQ(::mkdir(target.c_str(), 0700), 0);
  write_all(target + ".tmp", "someone else's");
  EXPECT_EQ(rvk_ball_table_save_file(t.t, target.c_str()), RVK_ERR_IO);
  EXPECT_TRUE(read_all(target + ".tmp") == "someone else's");
  EXPECT_EQ(dir.files().size(), 2u);  // adir, adir.tmp: the library's temporary is gone
  // save_file(t, "") used to remove ./.tmp.
  char cwd[4096];
  ASSERT_NE(::getcwd(cwd, sizeof cwd), nullptr);
  ASSERT_EQ(::chdir(dir.path.c_str()), 0);
  write_all(".tmp", "not the library's");
  const int32_t st = rvk_ball_table_save_file(t.t, "");
  const std::string kept = read_all(".tmp");
  ASSERT_EQ(::chdir(cwd), 0);
  EXPECT_EQ(st, RVK_ERR_IO);
  EXPECT_TRUE(kept == "not the library's");
  EXPECT_EQ(dir.files().size(), 3u);
  // A directory that does not exist.
  EXPECT_EQ(rvk_ball_table_save_file(t.t, (dir.path + "/no/such/dir/t.bin").c_str()), RVK_ERR_IO);
}

TEST(TableFileIo, ConcurrentSavesToOnePathAllSucceed) {
  TempDir dir;
  Table t;
  ASSERT_EQ(rvk_ball_table_insert(t.t, 5), RVK_OK);
  const std::string path = dir.path + "/shared.bin";
  std::atomic<int> failures{0};
  auto saves = [&] {
    for (int i = 0; i < 150; ++i)
      if (rvk_ball_table_save_file(t.t, path.c_str()) != RVK_OK) ++failures;
  };
  std::vector<std::thread> threads;
  // (Emulated runs start no threads: qemu-user may hang in pthread_create, tests/CMakeLists.txt.)
  if (rvk_test::kEmulated) saves();
  else
    for (int k = 0; k < 4; ++k) threads.emplace_back(saves);
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(dir.files().size(), 1u);  // no temporary left behind
  Table u;
  EXPECT_EQ(rvk_ball_table_load_file(u.t, path.c_str()), RVK_OK);
}

TEST(TableFileIo, SavedFileHasTheUmaskMode) {
  TempDir dir;
  Table t;
  const std::string path = dir.path + "/m.bin";
  const mode_t old = ::umask(022);
  const int32_t st = rvk_ball_table_save_file(t.t, path.c_str());
  ::umask(old);
  ASSERT_EQ(st, RVK_OK);
  struct stat s;
  ASSERT_EQ(::stat(path.c_str(), &s), 0);
  EXPECT_EQ(s.st_mode & 0777, 0644u);
}

TEST(TableFileIo, LoadRefusesFifoWithoutBlocking) {
  TempDir dir;
  const std::string fifo = dir.path + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Table t;
  if (rvk_test::kEmulated) {  // no threads under qemu-user (a blocking load would hang here)
    EXPECT_EQ(rvk_ball_table_load_file(t.t, fifo.c_str()), RVK_ERR_IO);
  } else {
    std::future<int32_t> f =
        std::async(std::launch::async, [&] { return rvk_ball_table_load_file(t.t, fifo.c_str()); });
    if (f.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
      ADD_FAILURE() << "rvk_ball_table_load_file blocked on a FIFO";
      // Unblock it: a writer opens and closes the FIFO (the reader then sees end of file).
      const int fd = ::open(fifo.c_str(), O_WRONLY);
      if (fd >= 0) ::close(fd);
    }
    EXPECT_EQ(f.get(), RVK_ERR_IO);
  }
  // Also with a writer present (the FIFO would deliver bytes): still not a regular file.
  const int rfd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  const int wfd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  ASSERT_GE(wfd, 0);
  std::vector<uint8_t> junk(100, 1);
  ASSERT_EQ(::write(wfd, junk.data(), junk.size()), 100);
  EXPECT_EQ(rvk_ball_table_load_file(t.t, fifo.c_str()), RVK_ERR_IO);
  ::close(wfd);
  ::close(rfd);
}

TEST(TableFileIo, LoadRefusesDirectoriesAndDevices) {
  TempDir dir;
  Table t;
  EXPECT_EQ(rvk_ball_table_load_file(t.t, dir.path.c_str()), RVK_ERR_IO);
  EXPECT_EQ(rvk_ball_table_load_file(t.t, "/dev/null"), RVK_ERR_IO);
  if (::access("/dev/zero", R_OK) == 0) {
    EXPECT_EQ(rvk_ball_table_load_file(t.t, "/dev/zero"), RVK_ERR_IO);
  }
  // A symlink to a regular file is read (it is the file that must be regular).
  const std::string file = dir.path + "/t.bin", link = dir.path + "/link.bin";
  ASSERT_EQ(rvk_ball_table_save_file(t.t, file.c_str()), RVK_OK);
  ASSERT_EQ(::symlink(file.c_str(), link.c_str()), 0);
  EXPECT_EQ(rvk_ball_table_load_file(t.t, link.c_str()), RVK_OK);
  // Longer and shorter regular files are read boundedly and refused as corrupt.
  std::string data = read_all(file);
  write_all(file, data + std::string(1 << 20, 'x'));
  EXPECT_EQ(rvk_ball_table_load_file(t.t, file.c_str()), RVK_ERR_CORRUPT_DATA);
  write_all(file, data.substr(0, 100));
  EXPECT_EQ(rvk_ball_table_load_file(t.t, file.c_str()), RVK_ERR_CORRUPT_DATA);
}

}  // namespace

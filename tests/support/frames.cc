#include "tests/support/frames.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace rvk_test {

std::string shared_dir() {
  const char* env = std::getenv("RVK_SHARED_DIR");
  std::string dir = env && *env ? env : RVK_DEFAULT_SHARED_DIR;
  struct stat st;
  if (stat((dir + "/data/real").c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return {};
  return dir;
}

bool read_file(const std::string& path, std::vector<uint8_t>* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

bool parse_size_from_name(const std::string& name, int32_t* w, int32_t* h) {
  const size_t dot = name.rfind('.');
  const size_t us = name.rfind('_', dot);
  if (dot == std::string::npos || us == std::string::npos) return false;
  int ww = 0, hh = 0;
  char tail = 0;
  if (std::sscanf(name.c_str() + us + 1, "%dx%d%c", &ww, &hh, &tail) != 3 || tail != '.')
    return false;
  if (ww <= 0 || hh <= 0) return false;
  *w = ww;
  *h = hh;
  return true;
}

std::vector<Frame> real_frames() {
  std::vector<Frame> frames;
  const std::string dir = shared_dir();
  if (dir.empty()) return frames;
  const std::string real = dir + "/data/real";
  DIR* d = opendir(real.c_str());
  if (!d) return frames;
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() < 5 || name.compare(name.size() - 5, 5, ".yuyv") != 0) continue;
    Frame f;
    f.name = name;
    if (!parse_size_from_name(name, &f.width, &f.height)) continue;
    if (!read_file(real + "/" + name, &f.yuyv)) continue;
    if (f.yuyv.size() != static_cast<size_t>(f.width) * f.height * 2) continue;
    frames.push_back(std::move(f));
  }
  closedir(d);
  std::sort(frames.begin(), frames.end(),
            [](const Frame& a, const Frame& b) { return a.name < b.name; });
  return frames;
}

}  // namespace rvk_test

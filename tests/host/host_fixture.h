#ifndef TOPOGRID_TESTS_HOST_FIXTURE_H
#define TOPOGRID_TESTS_HOST_FIXTURE_H
// Test support for the host port: a scratch folder per test, and small files written into it.
#include <dirent.h>
#include <algorithm>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace host_test {

// A fresh folder under /tmp, removed with everything in it when the object goes.
class scratch_dir {
 public:
  scratch_dir() {
    char name[] = "/tmp/topogrid-host-test-XXXXXX";
    const char* made = mkdtemp(name);
    path_ = made ? made : "/tmp";
  }
  ~scratch_dir() {
    for (const std::string& f : files()) unlink((path_ + "/" + f).c_str());
    rmdir(path_.c_str());
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  // Names in the folder (hidden temporary files included), sorted.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    if (DIR* d = opendir(path_.c_str())) {
      while (dirent* e = readdir(d)) {
        const std::string n = e->d_name;
        if (n != "." && n != "..") names.push_back(n);
      }
      closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = file(name);
    FILE* f = fopen(p.c_str(), "wb");
    if (f) {
      fwrite(bytes.data(), 1, bytes.size(), f);
      fclose(f);
    }
    return p;
  }

 private:
  std::string path_;
};

// An 8-bit P5 PGM of the given grey values.
inline std::string pgm_bytes(int w, int h, const std::vector<unsigned char>& v, int maxval = 255) {
  std::string s =
      "P5\n# test\n" + std::to_string(w) + " " + std::to_string(h) + "\n" + std::to_string(maxval) + "\n";
  s.append(reinterpret_cast<const char*>(v.data()), v.size());
  return s;
}

inline std::string yaml_text(const std::string& image, const std::string& extra = "",
                             const std::string& resolution = "0.05",
                             const std::string& origin = "[0.0, 0.0, 0.0]") {
  return "image: " + image + "\nresolution: " + resolution + "\norigin: " + origin + "\n" + extra;
}

inline std::string read_all(const std::string& path) {
  std::string out;
  if (FILE* f = fopen(path.c_str(), "rb")) {
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
    fclose(f);
  }
  return out;
}

}  // namespace host_test

#endif

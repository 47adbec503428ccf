#include "tests/bad_input/Support.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <stdexcept>

namespace splkit::badinput {

BadInput refused(std::string name, std::string klass, std::vector<std::string> args,
                 std::vector<std::string> mentions) {
  BadInput c;
  c.name = klass + "_" + std::move(name);
  c.klass = std::move(klass);
  c.args = std::move(args);
  c.mentions = std::move(mentions);
  return c;
}

std::string nameSafe(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9')) {
      out += ch;
    } else if (ch == '-') {
      out += "minus";
    } else if (ch == '.') {
      out += "dot";
    } else if (ch == ',') {
      out += "_";
    } else if (ch == '+') {
      out += "plus";
    } else {
      out += "x";
    }
  }
  return out.empty() ? "empty" : out;
}

std::string cameraPng() {
  static const std::string png = [] {
    // A smooth gradient with a bright blob: a plain colour image (what it shows does not matter).
    cv::Mat image(480, 640, CV_8UC3);
    for (int y = 0; y < image.rows; ++y)
      for (int x = 0; x < image.cols; ++x)
        image.at<cv::Vec3b>(y, x) =
            cv::Vec3b(static_cast<unsigned char>(x / 3), static_cast<unsigned char>(y / 2),
                      static_cast<unsigned char>((x + y) % 256));
    std::vector<unsigned char> bytes;
    cv::imencode(".png", image, bytes);
    return std::string(bytes.begin(), bytes.end());
  }();
  return png;
}

std::string dataDir() {
  return SPLKIT_TEST_DATA_DIR;
}

void makeFifo(const std::string& path) {
  if (::mkfifo(path.c_str(), 0644) != 0) throw std::runtime_error(path + ": mkfifo failed");
}
void makeSymlink(const std::string& target, const std::string& path) {
  std::filesystem::create_symlink(target, path);
}
void makeFolder(const std::string& path) {
  std::filesystem::create_directories(path);
}
void makeSparseFile(const std::string& path, std::size_t bytes) {
  { std::ofstream(path, std::ios::binary) << "x"; }
  std::filesystem::resize_file(path, bytes);
}
void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(path + ": cannot write a case's file");
}
std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read a fixture");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string randomBytes(std::size_t count, unsigned seed) {
  std::mt19937 gen(seed);
  std::string out(count, '\0');
  for (char& ch : out)
    ch = static_cast<char>(gen() & 0xFFu);
  return out;
}

BadInput scenarioCase(std::string name, const std::string& text, std::vector<std::string> mentions) {
  BadInput c =
      refused(std::move(name), "scenario",
              {"sim", "--scenario", "{dir}/s.yaml", "--duration", "0.1", "--quiet"}, std::move(mentions));
  c.files = {{"s.yaml", text}};
  return c;
}

std::string scenarioText(const std::string& extra, const std::string& teams) {
  const std::string defaultTeams = "teams:\n  - number: 5\n    robots: [{player: 1, at: [-1.0, 0.0, 0.0]}]\n";
  // A key `extra` sets replaces the plain scenario's (a YAML map may not hold a key twice).
  std::string text;
  for (const std::string line :
       {"name: bad", "duration: 1", "seed: 1", "fidelity: kinematic", "game: {referee: false}"}) {
    const std::string key = line.substr(0, line.find(':') + 1);
    if (extra.rfind(key, 0) != 0 && extra.find("\n" + key) == std::string::npos) text += line + "\n";
  }
  return text + (teams.empty() ? defaultTeams : teams) + extra;
}

}  // namespace splkit::badinput

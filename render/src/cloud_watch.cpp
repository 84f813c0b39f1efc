#include "handloco/render/cloud_watch.hpp"

#include <algorithm>
#include <array>
#include <exception>
#include <iostream>
#include <string_view>
#include <system_error>

#include "handloco/io/input_error.hpp"

namespace handloco::render {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool is_map_extension(const fs::path& file) {
  const std::string ext = lower(file.extension().string());
  return ext == ".ply" || ext == ".pcd";
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

bool is_temporary_name(const fs::path& file) {
  const std::string name = lower(file.filename().string());
  if (name.empty() || name.front() == '.' || name.back() == '~') return true;
  for (std::string_view marker : {".tmp", ".part", ".partial", ".swp"}) {
    if (name.find(marker) != std::string::npos) return true;
  }
  return false;
}

std::optional<fs::path> newest_map_file(const fs::path& dir) {
  std::optional<fs::path> best;
  fs::file_time_type best_time{};
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const fs::path& file = it->path();
    if (!is_map_extension(file) || is_temporary_name(file)) continue;
    std::error_code e;
    if (!it->is_regular_file(e) || e) continue;
    const fs::file_time_type time = it->last_write_time(e);
    if (e) continue;  // gone between the listing and the look: the next poll sees
    if (!best || time > best_time || (time == best_time && file.filename() > best->filename())) {
      best = file;
      best_time = time;
    }
  }
  return best;
}

CloudWatch::CloudWatch(CloudWatchOptions options) : options_(std::move(options)) {
  std::error_code error;
  const fs::file_status status = fs::status(options_.path, error);
  if (error || !fs::exists(status)) throw InputError(options_.path.string(), 0, "--watch: no such file or directory");
  directory_ = fs::is_directory(status);
  if (options_.current) {
    // The caller's map: its file as it is now is done, not a candidate.
    std::error_code e;
    const fs::path& file = *options_.current;
    done_ = Seen{file, fs::file_size(file, e), fs::last_write_time(file, e)};
    if (e) done_.reset();
  }
  thread_ = std::thread([this] { run(); });
}

CloudWatch::~CloudWatch() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void CloudWatch::say(const std::string& message) const {
  if (options_.on_message) {
    options_.on_message(message);
  } else {
    std::cerr << message << '\n';
  }
}

std::optional<CloudWatch::Seen> CloudWatch::look() const {
  std::optional<fs::path> file = directory_ ? newest_map_file(options_.path) : std::optional<fs::path>(options_.path);
  if (!file) return std::nullopt;
  std::error_code error;
  Seen seen{*file, fs::file_size(*file, error), {}};
  if (error) return std::nullopt;
  seen.mtime = fs::last_write_time(*file, error);
  if (error) return std::nullopt;
  return seen;
}

void CloudWatch::load(const Seen& seen) {
  done_ = seen;
  loading_ = true;
  struct Done {
    std::atomic<bool>& flag;
    ~Done() { flag = false; }
  } done{loading_};
  WatchedMap map;
  map.file = seen.file;
  try {
    const auto start = std::chrono::steady_clock::now();
    map.cloud = load_point_cloud(seen.file, CloudLoadOptions{options_.voxel_size, options_.axes});
    if (map.cloud.empty()) throw InputError(seen.file.string(), 0, "the map has no points");
    map.load_ms = ms_since(start);
    if (options_.prepare) {
      const auto prepare_start = std::chrono::steady_clock::now();
      options_.prepare(map);
      map.prepare_ms = ms_since(prepare_start);
    }
  } catch (const std::exception& e) {
    ++errors_;
    say(std::string("cloud: ") + e.what() + "; keeping the current map");
    return;
  }
  std::lock_guard lock(mutex_);
  ready_ = std::move(map);
  ++loads_;
  changed_.notify_all();
}

void CloudWatch::run() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (changed_.wait_for(lock, options_.poll, [this] { return stop_; })) return;
    }
    const std::optional<Seen> seen = look();
    if (!seen || seen == done_) {
      candidate_.reset();
      continue;
    }
    const auto now = std::chrono::steady_clock::now();
    if (seen != candidate_) {
      // New, or still being written: watch it settle.
      candidate_ = seen;
      candidate_since_ = now;
      continue;
    }
    if (now - candidate_since_ < options_.settle) continue;
    {
      // At most two maps: the one in use and the one waiting; the next is loaded
      // only once the frame loop has taken that one.
      std::lock_guard lock(mutex_);
      if (ready_) continue;
    }
    candidate_.reset();
    load(*seen);
  }
}

std::optional<WatchedMap> CloudWatch::take() {
  std::lock_guard lock(mutex_);
  if (!ready_) return std::nullopt;
  std::optional<WatchedMap> out = std::move(ready_);
  ready_.reset();
  changed_.notify_all();
  return out;
}

std::optional<WatchedMap> CloudWatch::wait_take(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!changed_.wait_for(lock, timeout, [this] { return ready_.has_value(); })) return std::nullopt;
  std::optional<WatchedMap> out = std::move(ready_);
  ready_.reset();
  changed_.notify_all();
  return out;
}

}  // namespace handloco::render

// Objects the GPU may still be using, kept until the frame that last used them has finished, so
// that replacing a scene, a target or a swapchain needs no wait for the queue to go idle.
//
// Frames are counted by the owner: retire(object, frame) says that frames up to and including
// `frame` may use the object; release_finished(frame) destroys what only frames up to `frame`
// used, once the owner knows the GPU finished them (a fence, or the frames-in-flight rule).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <utility>

namespace versor::gpu {

class RetireQueue {
 public:
  RetireQueue() = default;
  RetireQueue(const RetireQueue&) = delete;
  RetireQueue& operator=(const RetireQueue&) = delete;
  // Precondition: what is still held is safe to destroy (the owner waited for its frames).
  ~RetireQueue() = default;

  // Keeps `object` until release_finished(n) with n >= last_frame, and until everything retired
  // before it has gone (objects go in the order they came). A null object is ignored.
  template <class T>
  void retire(std::unique_ptr<T> object, uint64_t last_frame) {
    if (object) retire(std::shared_ptr<const void>(std::move(object)), last_frame);
  }
  // A shared object: this queue's reference goes then (the object with it if it was the last).
  void retire(std::shared_ptr<const void> object, uint64_t last_frame) {
    if (!object) return;
    held_.push_back({last_frame, std::move(object)});
  }
  // Destroys, oldest first, everything whose last frame is at most `finished_frame`.
  void release_finished(uint64_t finished_frame) {
    while (!held_.empty() && held_.front().last_frame <= finished_frame) held_.pop_front();
  }
  // Destroys everything (the owner waited for all its frames).
  void release_all() { held_.clear(); }
  size_t size() const { return held_.size(); }

 private:
  struct Held {
    uint64_t last_frame;
    std::shared_ptr<const void> object;  // type-erased: its deleter is the object's own
  };
  std::deque<Held> held_;
};

}  // namespace versor::gpu

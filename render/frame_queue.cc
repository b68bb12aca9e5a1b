#include "render/frame_queue.h"

namespace vmsim::render {

FrameQueue::FrameQueue(std::size_t capacity, std::size_t frame_bytes)
    : frame_bytes_(frame_bytes), storage_(capacity == 0 ? 1 : capacity) {
  for (auto& buffer : storage_) {
    buffer.resize(frame_bytes);
    free_.push_back(buffer.data());
  }
}

std::uint8_t* FrameQueue::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  free_cv_.wait(lock, [this] { return !free_.empty(); });
  std::uint8_t* frame = free_.front();
  free_.pop_front();
  return frame;
}

void FrameQueue::push(std::uint8_t* frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ready_.push_back(frame);
  }
  ready_cv_.notify_one();
}

void FrameQueue::closeInput() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    input_closed_ = true;
  }
  ready_cv_.notify_all();
}

std::uint8_t* FrameQueue::pop() {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_cv_.wait(lock, [this] { return !ready_.empty() || input_closed_; });
  if (ready_.empty()) return nullptr;
  std::uint8_t* frame = ready_.front();
  ready_.pop_front();
  return frame;
}

void FrameQueue::release(std::uint8_t* frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(frame);
  }
  free_cv_.notify_one();
}

}  // namespace vmsim::render

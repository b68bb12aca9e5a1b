// Bounded hand-off of fixed-size frame buffers from one producer to one consumer thread.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace vmsim::render {

// `capacity` buffers of `frame_bytes` each, allocated once. The producer acquire()s a free
// buffer (blocking while all are in flight), fills it and push()es it; the consumer pop()s,
// uses and release()s it. With capacity 2 this is double buffering.
class FrameQueue {
 public:
  FrameQueue(std::size_t capacity, std::size_t frame_bytes);

  // Producer side. acquire() blocks until a buffer is free.
  std::uint8_t* acquire();
  void push(std::uint8_t* frame);
  // No more frames will be pushed; pop() returns nullptr once the queue is drained.
  void closeInput();

  // Consumer side. pop() blocks until a frame is ready; nullptr after closeInput() + drain.
  std::uint8_t* pop();
  void release(std::uint8_t* frame);

  std::size_t frameBytes() const { return frame_bytes_; }

 private:
  std::size_t frame_bytes_;
  std::vector<std::vector<std::uint8_t>> storage_;
  std::deque<std::uint8_t*> free_;
  std::deque<std::uint8_t*> ready_;
  bool input_closed_ = false;
  std::mutex mutex_;
  std::condition_variable free_cv_;
  std::condition_variable ready_cv_;
};

}  // namespace vmsim::render

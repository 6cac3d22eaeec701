#pragma once
// The Beast body of the server's responses: text that is the response's own (made for it) or
// shared with a cache without a copy (answer_cache's JSON answers, static_files' files). A shared
// text is held by the response until it is destroyed, that is after it was written.
//
// Only for writing (responses); the server never reads a message into it. Threading: a value is
// the response's, used on one thread at a time; the shared text is const, read by any.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include <boost/asio/buffer.hpp>
#include <boost/beast/core/error.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/optional.hpp>

namespace insoled::server::http {

struct text_body {
  class value_type {
   public:
    value_type& operator=(std::string own) {
      own_ = std::move(own);
      shared_.reset();
      return *this;
    }
    // `text` not null.
    void share(std::shared_ptr<const std::string> text) {
      shared_ = std::move(text);
      own_.clear();
    }
    std::string_view text() const { return shared_ ? std::string_view(*shared_) : std::string_view(own_); }
    std::size_t size() const { return text().size(); }
    void clear() {
      own_.clear();
      shared_.reset();
    }

   private:
    std::string own_;
    std::shared_ptr<const std::string> shared_;  // used instead of own_ when set
  };

  static std::uint64_t size(const value_type& v) { return v.size(); }

  // Beast's BodyWriter: the text in one buffer.
  class writer {
   public:
    using const_buffers_type = boost::asio::const_buffer;
    template <bool is_request, class Fields>
    writer(const boost::beast::http::header<is_request, Fields>&, const value_type& v) : text_(v.text()) {}
    void init(boost::beast::error_code& ec) { ec = {}; }
    boost::optional<std::pair<const_buffers_type, bool>> get(boost::beast::error_code& ec) {
      ec = {};
      return {{const_buffers_type(text_.data(), text_.size()), false}};
    }

   private:
    std::string_view text_;
  };
};

}  // namespace insoled::server::http

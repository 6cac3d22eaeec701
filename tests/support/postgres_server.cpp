#include "tests/support/postgres_server.hpp"

#include <arpa/inet.h>
#include <cctype>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <libpq-fe.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sstream>
#include <stdexcept>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "tests/support/process.hpp"

namespace insoled::test {

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string bin_dir = "/usr/lib/postgresql/15/bin";

std::uint16_t free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error("postgres_server: socket() failed");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(fd);
    throw std::runtime_error("postgres_server: no free loopback port");
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

// argv run as the postgres user (when we are root) or as ourselves.
std::vector<std::string> as_user(bool as_postgres, std::vector<std::string> argv, bool pdeathsig) {
  if (!as_postgres) return argv;
  std::vector<std::string> out = {"/usr/bin/setpriv", "--reuid=postgres", "--regid=postgres", "--init-groups"};
  if (pdeathsig) out.push_back("--pdeathsig=KILL");
  out.push_back("--");
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

}  // namespace

postgres_server::postgres_server() {
  std::string tmpl = (fs::temp_directory_path() / "insoled-pg-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("postgres_server: mkdtemp failed");
  dir_ = tmpl;
  as_postgres_ = ::geteuid() == 0;
  if (as_postgres_) {
    const passwd* pw = ::getpwnam("postgres");
    if (!pw)
      throw std::runtime_error(
          "postgres_server: running as root and there is no postgres user "
          "(install Debian's postgresql: scripts/install-deps.sh)");
    if (::chown(dir_.c_str(), pw->pw_uid, pw->pw_gid) != 0)
      throw std::runtime_error("postgres_server: cannot chown " + dir_.string());
  }
  port_ = free_loopback_port();
  const auto r = run_process(as_user(as_postgres_,
                                     {bin_dir + "/initdb", "-D", (dir_ / "data").string(), "-U", "insoled",
                                      "--auth=trust", "-E", "UTF8", "--locale=C", "--no-sync", "--no-instructions"},
                                     false),
                             {}, 60s);
  if (r.exit_code != 0) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    throw std::runtime_error("postgres_server: initdb failed (" + std::to_string(r.exit_code) + "): " + r.err);
  }
  start();
}

postgres_server::~postgres_server() {
  stop();
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::string postgres_server::url(const std::string& dbname) const {
  return "postgresql://insoled@127.0.0.1:" + std::to_string(port_) + "/" + dbname;
}

void postgres_server::start() {
  if (pid_ > 0) return;
  const auto argv =
      as_user(as_postgres_,
              {bin_dir + "/postgres", "-D", (dir_ / "data").string(), "-k", dir_.string(), "-p", std::to_string(port_),
               "-c", "listen_addresses=127.0.0.1", "-c", "fsync=off", "-c", "synchronous_commit=off", "-c",
               "full_page_writes=off", "-c", "max_connections=200", "-c", "shared_buffers=64MB"},
              true);
  const std::string log = (dir_ / "postgres.log").string();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("postgres_server: fork failed");
  if (pid_ == 0) {
    const int null_fd = ::open("/dev/null", O_RDONLY);
    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    exec_or_exit(argv);
  }
  wait_ready(60s);
}

void postgres_server::wait_ready(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const std::string conninfo =
      "host=127.0.0.1 port=" + std::to_string(port_) + " user=insoled dbname=postgres connect_timeout=2";
  for (;;) {
    if (PQping(conninfo.c_str()) == PQPING_OK) return;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("postgres_server: postgres exited at start: " + log_tail());
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      kill_hard();
      throw std::runtime_error("postgres_server: postgres does not accept connections after " +
                               std::to_string(timeout.count()) + " ms: " + log_tail());
    }
    std::this_thread::sleep_for(20ms);  // the poll interval of a wait with a deadline
  }
}

bool postgres_server::stop(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return true;
  ::kill(pid_, SIGINT);  // fast shutdown, as pg_ctl stop -m fast
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return true;
    }
    std::this_thread::sleep_for(10ms);
  }
  kill_hard();
  return false;
}

void postgres_server::kill_hard() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  // The postmaster's children notice it is gone and exit; a new one refuses to start while they
  // hold the shared memory, so wait (bounded) until the port is free of them.
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  const std::string conninfo =
      "host=127.0.0.1 port=" + std::to_string(port_) + " user=insoled dbname=postgres connect_timeout=1";
  while (PQping(conninfo.c_str()) != PQPING_NO_RESPONSE && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
}

void postgres_server::create_database(const std::string& name) const {
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw std::runtime_error("postgres_server: database names are [A-Za-z0-9_]");
  PGconn* c = PQconnectdb(("host=127.0.0.1 port=" + std::to_string(port_) + " user=insoled dbname=postgres").c_str());
  std::string error;
  if (PQstatus(c) != CONNECTION_OK) {
    error = PQerrorMessage(c);
  } else {
    PGresult* r = PQexec(c, ("CREATE DATABASE " + name).c_str());
    if (PQresultStatus(r) != PGRES_COMMAND_OK) error = PQresultErrorMessage(r);
    PQclear(r);
  }
  PQfinish(c);
  if (!error.empty()) throw std::runtime_error("postgres_server: CREATE DATABASE " + name + ": " + error);
}

std::string postgres_server::log_tail() const {
  std::ifstream in(dir_ / "postgres.log");
  std::stringstream s;
  s << in.rdbuf();
  auto text = s.str();
  return text.size() > 2000 ? text.substr(text.size() - 2000) : text;
}

}  // namespace insoled::test

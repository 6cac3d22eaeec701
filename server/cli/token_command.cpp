// `insoled token create --user NAME [--expires-days N]`, `token list`, `token revoke ID`: API
// tokens for export scripts (`Authorization: Bearer ...`), in the daemon's database.
#include <iostream>
#include <memory>
#include <optional>

#include "server/base/utc_text.hpp"
#include "server/cli/auth_database.hpp"
#include "server/cli/commands.hpp"

namespace insoled::server::cli {

namespace {

struct token_options {
  config_flags config;
  std::string user;
  int expires_days = 0;  // 0: never (the option is 1..3650)
  std::int64_t id = 0;
};

// "active", "revoked" or "expired" at `now_s`.
const char* token_state(const auth::token_info& t, double now_s) {
  if (t.revoked_t_s) return "revoked";
  if (t.expires_t_s && now_s >= *t.expires_t_s) return "expired";
  return "active";
}

}  // namespace

void add_token_command(CLI::App& app, command_registry& out) {
  auto* token = app.add_subcommand("token", "Manage API tokens for scripts (in storage.database)");
  token->require_subcommand(1);

  {
    auto o = std::make_shared<token_options>();
    auto* sub = token->add_subcommand("create", "Create a token; printed once, alone on the last line");
    sub->add_option("--user", o->user, "The user the token acts as")->required();
    sub->add_option("--expires-days", o->expires_days, "Days until it expires (1..3650; default: never)")
        ->check(CLI::Range(1, 3650));
    add_config_flags(*sub, o->config);
    out.push_back({sub, [o] {
                     const double now_s = wall_now_s();
                     const auto days = o->expires_days > 0 ? std::optional(o->expires_days) : std::nullopt;
                     const auto t = open_auth_database(o->config)->create_token(o->user, days, now_s);
                     std::cout << "token " << t.id << " for " << o->user << ", "
                               << (t.expires_t_s ? "expires " + utc_text(*t.expires_t_s) : std::string("never expires"))
                               << "; shown only now:\n"
                               << t.token << std::endl;
                     return exit_ok;
                   }});
  }
  {
    auto o = std::make_shared<token_options>();
    auto* sub = token->add_subcommand("list", "List the tokens: id, user, created, expires, state");
    add_config_flags(*sub, o->config);
    out.push_back({sub, [o] {
                     const double now_s = wall_now_s();
                     for (const auto& t : open_auth_database(o->config)->tokens())
                       std::cout << t.id << '\t' << t.user << '\t' << utc_text(t.created_t_s) << '\t'
                                 << (t.expires_t_s ? utc_text(*t.expires_t_s) : std::string("never")) << '\t'
                                 << token_state(t, now_s) << '\n';
                     return exit_ok;
                   }});
  }
  {
    auto o = std::make_shared<token_options>();
    auto* sub = token->add_subcommand("revoke", "Revoke a token at once");
    sub->add_option("id", o->id, "The token's id (see `insoled token list`)")->required();
    add_config_flags(*sub, o->config);
    out.push_back({sub, [o] {
                     open_auth_database(o->config)->revoke_token(o->id, wall_now_s());
                     std::cout << "revoked token " << o->id << "\n";
                     return exit_ok;
                   }});
  }
}

}  // namespace insoled::server::cli

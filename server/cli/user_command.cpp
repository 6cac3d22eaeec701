// `insoled user add NAME --role clinician|admin`, `user passwd NAME`, `user remove NAME`,
// `user list`: the dashboard's accounts in the daemon's database (server/auth/auth_service.hpp).
// Passwords come from a prompt on a terminal, else one line of stdin.
#include <iostream>
#include <memory>

#include "server/base/utc_text.hpp"
#include "server/cli/auth_database.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/password_prompt.hpp"

namespace insoled::server::cli {

namespace {

struct user_options {
  config_flags config;
  std::string name;
  std::string role = "clinician";
};

// A leaf under `insoled user` taking NAME (unless `with_name` is false) and the config flags.
std::pair<CLI::App*, std::shared_ptr<user_options>> add_leaf(CLI::App& user, const std::string& name,
                                                             const std::string& what, bool with_name) {
  auto o = std::make_shared<user_options>();
  auto* sub = user.add_subcommand(name, what);
  if (with_name) sub->add_option("name", o->name, "User name: 1-64 of a-z, 0-9, '.', '_', '-'")->required();
  add_config_flags(*sub, o->config);
  return {sub, o};
}

}  // namespace

void add_user_command(CLI::App& app, command_registry& out) {
  auto* user = app.add_subcommand("user", "Manage the dashboard's users (in storage.database)");
  user->require_subcommand(1);

  {
    auto [sub, o] = add_leaf(*user, "add", "Add a user; the password from a prompt, or one line of stdin", true);
    sub->add_option("--role", o->role, "clinician (reads the wearers' data) or admin (also manages users)")
        ->check(CLI::IsMember({"clinician", "admin"}));
    out.push_back({sub, [o = o] {
                     auto logins = open_auth_database(o->config);
                     const auto password = read_new_password("password for " + o->name);
                     const auto u = logins->add_user(o->name, *auth::parse_role(o->role), password, wall_now_s());
                     std::cout << "added user " << u.name << " (" << auth::role_name(u.r) << ")\n";
                     return exit_ok;
                   }});
  }
  {
    auto [sub, o] = add_leaf(*user, "passwd", "Set a user's password (ends its sessions)", true);
    out.push_back({sub, [o = o] {
                     auto logins = open_auth_database(o->config);
                     const auto password = read_new_password("new password for " + o->name);
                     logins->set_password(o->name, password);
                     std::cout << "password of " << o->name << " changed\n";
                     return exit_ok;
                   }});
  }
  {
    auto [sub, o] = add_leaf(*user, "remove", "Remove a user with its sessions and API tokens", true);
    out.push_back({sub, [o = o] {
                     open_auth_database(o->config)->remove_user(o->name);
                     std::cout << "removed user " << o->name << "\n";
                     return exit_ok;
                   }});
  }
  {
    auto [sub, o] = add_leaf(*user, "list", "List the users: id, name, role, created (UTC)", false);
    out.push_back({sub, [o = o] {
                     for (const auto& u : open_auth_database(o->config)->users())
                       std::cout << u.id << '\t' << u.name << '\t' << auth::role_name(u.r) << '\t'
                                 << utc_text(u.created_t_s) << '\n';
                     return exit_ok;
                   }});
  }
}

}  // namespace insoled::server::cli

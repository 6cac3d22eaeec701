// `insoled hub [--config FILE] [--set key=value ...]`: the clinic's server over PostgreSQL
// (server/hub/hub_main.hpp). Its administration, on the database of hub.database_url:
//   insoled hub wearer add ID --name NAME --group healthy|patient --tz ZONE --height M [--device TEXT]
//   insoled hub wearer list
//   insoled hub device-token WEARER          a new token for the home (the old one revoked)
//   insoled hub user add NAME --role clinician|admin   (password: prompt, else one line of stdin)
//   insoled hub user list | user remove NAME
//   insoled hub token create --user NAME [--expires-days N]
//   insoled hub assign USER WEARER | unassign USER WEARER
// Secrets are printed once, alone on the last line.
#include <iostream>
#include <memory>

#include "config/config_error.hpp"
#include "db/postgres/hub_accounts.hpp"
#include "db/postgres/hub_records.hpp"
#include "db/postgres/hub_schema.hpp"
#include "server/cli/auth_database.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/config_flags.hpp"
#include "server/cli/password_prompt.hpp"
#include "server/hub/hub_admin.hpp"
#include "server/hub/hub_main.hpp"

namespace insoled::server::cli {

namespace {

struct hub_options {
  config_flags config;
  std::string a, b;  // the positional arguments
  std::string name, group = "patient", tz = "UTC", device, role = "clinician";
  double height_m = 1.70;
  int expires_days = 0;
};

// The hub's database, migrated. Throws config_error, std::runtime_error (no database_url).
db::pg::connection open_hub(const config_flags& f) {
  const auto c = load(f);
  if (c.hub.database_url.empty()) throw std::runtime_error("hub.database_url must be set (--config or --set)");
  db::pg::connection conn(c.hub.database_url);
  db::pg::migrate_hub(conn);
  return conn;
}

std::shared_ptr<hub_options> leaf(CLI::App& parent, const std::string& name, const std::string& what, CLI::App*& sub) {
  auto o = std::make_shared<hub_options>();
  sub = parent.add_subcommand(name, what);
  add_config_flags(*sub, o->config);
  return o;
}

}  // namespace

void add_hub_command(CLI::App& app, command_registry& out) {
  auto serve = std::make_shared<config_flags>();
  auto* hub = app.add_subcommand("hub", "Run the clinic hub over PostgreSQL (hub.database_url), or administer it");
  add_config_flags(*hub, *serve);
  hub->require_subcommand(0, 1);

  auto* wearer = hub->add_subcommand("wearer", "The hub's wearers");
  wearer->require_subcommand(1);
  {
    CLI::App* sub = nullptr;
    auto o = leaf(*wearer, "add", "Add a wearer, or update one with the same id", sub);
    sub->add_option("id", o->a, "Wearer id: 1-64 of letters, digits, '.', '-', '_'")->required();
    sub->add_option("--name", o->name, "The label a clinician reads")->required();
    sub->add_option("--group", o->group, "healthy or patient")->check(CLI::IsMember({"healthy", "patient"}));
    sub->add_option("--tz", o->tz, "IANA time zone of the wearer's days (Europe/Berlin)");
    sub->add_option("--height", o->height_m, "Height in m (0.5-2.5)");
    sub->add_option("--device", o->device, "The insole (free text)");
    out.push_back({sub, [o] {
                     auto c = open_hub(o->config);
                     hub::put_wearer_checked(c, {o->a, o->name, o->group, o->tz, o->height_m, o->device, wall_now_s()});
                     std::cout << "wearer " << o->a << " (" << o->name << ", " << o->group << ", " << o->tz << ")\n";
                     return exit_ok;
                   }});
  }
  {
    CLI::App* sub = nullptr;
    auto o = leaf(*wearer, "list", "List the wearers: id, name, group, zone, height", sub);
    out.push_back({sub, [o] {
                     auto c = open_hub(o->config);
                     for (const auto& w : db::pg::all_wearers(c))
                       std::cout << w.id << '\t' << w.name << '\t' << w.group << '\t' << w.tz << '\t' << w.height_m
                                 << '\n';
                     return exit_ok;
                   }});
  }
  {
    CLI::App* sub = nullptr;
    auto o = leaf(*hub, "device-token", "A new device token for a wearer's home (revokes the previous one)", sub);
    sub->add_option("wearer", o->a, "Wearer id")->required();
    out.push_back({sub, [o] {
                     auto c = open_hub(o->config);
                     const auto token = hub::create_device_token(c, o->a, wall_now_s());
                     std::cout << "device token for " << o->a << " (uplink.token at the home); shown only now:\n"
                               << token << std::endl;
                     return exit_ok;
                   }});
  }
  auto* user = hub->add_subcommand("user", "The hub's clinicians and admins");
  user->require_subcommand(1);
  {
    CLI::App* sub = nullptr;
    auto o = leaf(*user, "add", "Add a user; the password from a prompt, or one line of stdin", sub);
    sub->add_option("name", o->a, "User name: 1-64 of a-z, 0-9, '.', '_', '-'")->required();
    sub->add_option("--role", o->role, "clinician (sees the wearers assigned) or admin (sees all)")
        ->check(CLI::IsMember({"clinician", "admin"}));
    out.push_back({sub, [o] {
                     auto c = open_hub(o->config);
                     const auto password = read_new_password("password for " + o->a);
                     hub::add_user_checked(c, o->a, o->role, password, wall_now_s());
                     std::cout << "added user " << o->a << " (" << o->role << ")\n";
                     return exit_ok;
                   }});
  }
  {
    CLI::App* sub = nullptr;
    auto o = leaf(*user, "list", "List the users: id, name, role, the wearers they follow", sub);
    out.push_back({sub, [o] {
                     auto c = open_hub(o->config);
                     for (const auto& u : db::pg::list_users(c)) {
                       std::cout << u.id << '\t' << u.name << '\t' << u.role << '\t';
                       const auto ws = db::pg::assigned_wearers(c, u.id);
                       for (std::size_t i = 0; i < ws.size(); ++i) std::cout << (i ? "," : "") << ws[i];
                       std::cout << '\n';
                     }
                     return exit_ok;
                   }});
  }
  {
    CLI::App* sub = nullptr;
    auto o = leaf(*user, "remove", "Remove a user with its sessions, tokens and assignments", sub);
    sub->add_option("name", o->a, "User name")->required();
    out.push_back({sub, [o] {
                     auto c = open_hub(o->config);
                     hub::remove_user_checked(c, o->a);  // the last admin stays, as over HTTP
                     std::cout << "removed user " << o->a << "\n";
                     return exit_ok;
                   }});
  }
  {
    auto* token = hub->add_subcommand("token", "API tokens of the hub's users, for export scripts");
    token->require_subcommand(1);
    CLI::App* sub = nullptr;
    auto o = leaf(*token, "create", "Create a token; printed once, alone on the last line", sub);
    sub->add_option("--user", o->a, "The user the token acts as")->required();
    sub->add_option("--expires-days", o->expires_days, "Days until it expires (1..3650; default: never)")
        ->check(CLI::Range(1, 3650));
    out.push_back({sub, [o] {
                     auto c = open_hub(o->config);
                     const auto days = o->expires_days > 0 ? std::optional(o->expires_days) : std::nullopt;
                     const auto t = hub::create_api_token(c, o->a, days, wall_now_s());
                     std::cout << "token for " << o->a << "; shown only now:\n" << t.token << std::endl;
                     return exit_ok;
                   }});
  }
  for (const bool add : {true, false}) {
    CLI::App* sub = nullptr;
    auto o = leaf(*hub, add ? "assign" : "unassign",
                  add ? "Let a clinician see a wearer" : "Stop a clinician seeing a wearer", sub);
    sub->add_option("user", o->a, "User name")->required();
    sub->add_option("wearer", o->b, "Wearer id")->required();
    out.push_back({sub, [o, add] {
                     auto c = open_hub(o->config);
                     if (add)
                       hub::assign_checked(c, o->a, o->b);
                     else
                       hub::unassign_checked(c, o->a, o->b);
                     std::cout << o->a << (add ? " follows " : " no longer follows ") << o->b << "\n";
                     return exit_ok;
                   }});
  }
  // Last: the leaves above run when one of them was parsed.
  out.push_back({hub, [serve]() -> int {
                   config::daemon_config c;
                   try {
                     c = load(*serve);
                   } catch (const config::config_error& e) {
                     std::cerr << e.what() << "\n";
                     return exit_failure;
                   }
                   return hub::run_hub(c);
                 }});
}

}  // namespace insoled::server::cli

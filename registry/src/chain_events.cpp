#include "chain_events.h"

namespace han::registry::chain_events {

Result<bool> claim_id(sql::Db& db, const std::string& event_id, std::string_view kind, const std::string& payload) {
  if (event_id.empty()) return make_error("missing_event_id", "chain events need their event id", "event_id");
  auto& st = db.q("SELECT kind, payload FROM chain_events WHERE event_id = ?1", event_id);
  if (st.step()) {
    const bool same = st.text(0) == kind && st.text(1) == payload;
    st.reset();
    if (!same) return make_error("event_id_conflict", "event id already used for a different event", "event_id");
    return true;
  }
  db.q("INSERT INTO chain_events(event_id, kind, payload) VALUES(?1, ?2, ?3)", event_id, kind, payload).run();
  return false;
}

}  // namespace han::registry::chain_events

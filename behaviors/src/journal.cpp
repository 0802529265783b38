#include <tandem/behaviors/journal.hpp>

#include <sqlite3.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tandem::behaviors {

namespace {

constexpr const char* kSchema = "tandem.journal.v1";
constexpr int kBusyTimeoutMs = 5000;

constexpr const char* kCreateTables = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs(
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  scenario_path TEXT NOT NULL,
  scenario_hash TEXT NOT NULL,
  seed INTEGER NOT NULL,
  target TEXT NOT NULL,
  started_at TEXT NOT NULL,
  finished_at TEXT,
  status TEXT NOT NULL,
  resumed_from INTEGER REFERENCES runs(id));
CREATE TABLE IF NOT EXISTS steps(
  run_id INTEGER NOT NULL REFERENCES runs(id),
  idx INTEGER NOT NULL,
  task TEXT NOT NULL,
  object TEXT NOT NULL,
  state TEXT NOT NULL,
  reason TEXT NOT NULL,
  attempts INTEGER NOT NULL,
  plan TEXT NOT NULL,
  execution TEXT NOT NULL,
  world TEXT NOT NULL,
  completed_in_run INTEGER,
  updated_at TEXT NOT NULL,
  PRIMARY KEY(run_id, idx));
)sql";

constexpr const char* kNow = "strftime('%Y-%m-%dT%H:%M:%fZ','now')";

std::string text(sqlite3_stmt* st, int col) {
  const unsigned char* t = sqlite3_column_text(st, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

std::optional<std::int64_t> optionalInt(sqlite3_stmt* st, int col) {
  if (sqlite3_column_type(st, col) == SQLITE_NULL) return std::nullopt;
  return sqlite3_column_int64(st, col);
}

}  // namespace

const char* toString(StepState s) {
  switch (s) {
    case StepState::started: return "started";
    case StepState::planned: return "planned";
    case StepState::executed: return "executed";
    case StepState::succeeded: return "succeeded";
    case StepState::failed: return "failed";
    case StepState::skipped: return "skipped";
  }
  return "unknown";
}

StepState stepStateFromString(const std::string& s) {
  for (StepState v : {StepState::started, StepState::planned, StepState::executed, StepState::succeeded,
                      StepState::failed, StepState::skipped}) {
    if (s == toString(v)) return v;
  }
  throw JournalError("unknown step state '" + s + "' in the journal");
}

/// Owns the connection; every statement is prepared, bound and finalised here.
struct RunJournal::Impl {
  std::string path;
  sqlite3* db{nullptr};

  ~Impl() {
    if (db) sqlite3_close(db);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw JournalError(path + ": " + what + (db ? std::string(" (SQLite: ") + sqlite3_errmsg(db) + ")" : ""));
  }

  void exec(const std::string& sql, const char* what) const {
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err ? err : "unknown error";
      sqlite3_free(err);
      throw JournalError(path + ": " + what + " (SQLite: " + msg + ")");
    }
  }

  /// A prepared statement, finalised when it goes out of scope.
  class Statement {
   public:
    Statement(const Impl& impl, const std::string& sql) : impl_(impl) {
      if (sqlite3_prepare_v2(impl.db, sql.c_str(), -1, &st_, nullptr) != SQLITE_OK)
        impl.fail("cannot read the journal");
    }
    ~Statement() { sqlite3_finalize(st_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int i, const std::string& v) {
      check(sqlite3_bind_text(st_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
      return *this;
    }
    Statement& bind(int i, std::int64_t v) {
      check(sqlite3_bind_int64(st_, i, v));
      return *this;
    }
    Statement& bind(int i, const std::optional<std::int64_t>& v) {
      check(v ? sqlite3_bind_int64(st_, i, *v) : sqlite3_bind_null(st_, i));
      return *this;
    }
    /// true while there is a row; false when done.
    bool step() {
      const int rc = sqlite3_step(st_);
      if (rc == SQLITE_ROW) return true;
      if (rc == SQLITE_DONE) return false;
      impl_.fail("cannot access the journal");
    }
    [[nodiscard]] sqlite3_stmt* get() const { return st_; }

   private:
    void check(int rc) const {
      if (rc != SQLITE_OK) impl_.fail("cannot bind a journal value");
    }
    const Impl& impl_;
    sqlite3_stmt* st_{nullptr};
  };

  bool hasTable(const std::string& name) const {
    Statement st(*this, "SELECT 1 FROM sqlite_master WHERE type='table' AND name=?");
    st.bind(1, name);
    return st.step();
  }

  void open(Mode mode) {
    if (mode == Mode::open_existing && !std::filesystem::exists(path)) {
      throw JournalError(path + ": no such journal file");
    }
    const int flags = SQLITE_OPEN_READWRITE | (mode == Mode::create ? SQLITE_OPEN_CREATE : 0);
    if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) fail("cannot open the journal");
    sqlite3_busy_timeout(db, kBusyTimeoutMs);
    // The first read of the file: a file that is not SQLite fails here.
    bool tables = false;
    try {
      tables = hasTable("meta") || hasTable("runs");
    } catch (const JournalError&) { fail("not a tandem run journal"); }
    if (!tables) {
      Statement any(*this, "SELECT count(*) FROM sqlite_master");
      any.step();
      const bool empty = sqlite3_column_int64(any.get(), 0) == 0;
      if (mode == Mode::open_existing || !empty) {
        throw JournalError(path + ": not a tandem run journal (it has no tandem tables)");
      }
    }
    {
      // WAL: a commit is durable and readers never see a half-written step.
      Statement wal(*this, "PRAGMA journal_mode=WAL");
      if (!wal.step() || text(wal.get(), 0) != "wal") fail("cannot switch the journal to WAL mode");
    }
    exec("PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON", "cannot configure the journal");
    if (!tables) {
      exec(std::string("BEGIN; ") + kCreateTables + "INSERT INTO meta(key, value) VALUES('schema', '" + kSchema +
               "'); COMMIT;",
           "cannot create the journal tables");
    }
    Statement schema(*this, "SELECT value FROM meta WHERE key='schema'");
    const std::string found = schema.step() ? text(schema.get(), 0) : "";
    if (found != kSchema) {
      throw JournalError(path + ": not a tandem run journal (schema '" + found + "', expected '" + kSchema + "')");
    }
    if (!hasTable("runs") || !hasTable("steps"))
      throw JournalError(path + ": not a tandem run journal (tables missing)");
  }

  std::int64_t insertRun(const JournalRun& run) {
    Statement st(*this, std::string("INSERT INTO runs(scenario_path, scenario_hash, seed, target, started_at, status, "
                                    "resumed_from) VALUES(?, ?, ?, ?, ") +
                            kNow + ", 'running', ?)");
    st.bind(1, run.scenario_path).bind(2, run.scenario_hash).bind(3, static_cast<std::int64_t>(run.seed));
    st.bind(4, run.target).bind(5, run.resumed_from);
    st.step();
    return sqlite3_last_insert_rowid(db);
  }

  JournalRun readRun(sqlite3_stmt* st) const {
    JournalRun r;
    r.id = sqlite3_column_int64(st, 0);
    r.scenario_path = text(st, 1);
    r.scenario_hash = text(st, 2);
    r.seed = static_cast<std::uint64_t>(sqlite3_column_int64(st, 3));
    r.target = text(st, 4);
    r.started_at = text(st, 5);
    r.finished_at = text(st, 6);
    r.status = text(st, 7);
    r.resumed_from = optionalInt(st, 8);
    return r;
  }
};

namespace {
constexpr const char* kRunColumns =
    "SELECT id, scenario_path, scenario_hash, seed, target, started_at, finished_at, status, resumed_from FROM runs ";
}

RunJournal::RunJournal(const std::string& path, Mode mode) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->open(mode);
}

RunJournal::~RunJournal() = default;
RunJournal::RunJournal(RunJournal&&) noexcept = default;
RunJournal& RunJournal::operator=(RunJournal&&) noexcept = default;

const std::string& RunJournal::path() const { return impl_->path; }

std::int64_t RunJournal::beginRun(const JournalRun& run) { return impl_->insertRun(run); }

std::int64_t RunJournal::beginResumedRun(const JournalRun& run, std::int64_t from, int completed_steps) {
  impl_->exec("BEGIN IMMEDIATE", "cannot start a journal transaction");
  try {
    JournalRun r = run;
    r.resumed_from = from;
    const std::int64_t id = impl_->insertRun(r);
    Impl::Statement copy(*impl_, std::string("INSERT INTO steps(run_id, idx, task, object, state, reason, attempts, "
                                             "plan, execution, world, completed_in_run, updated_at) "
                                             "SELECT ?, idx, task, object, state, reason, attempts, plan, execution, "
                                             "world, COALESCE(completed_in_run, run_id), ") +
                                     kNow + " FROM steps WHERE run_id = ? AND idx <= ?");
    copy.bind(1, id).bind(2, from).bind(3, static_cast<std::int64_t>(completed_steps));
    copy.step();
    Impl::Statement mark(*impl_, "UPDATE runs SET status = 'resumed' WHERE id = ?");
    mark.bind(1, from);
    mark.step();
    impl_->exec("COMMIT", "cannot commit the resumed run");
    return id;
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void RunJournal::finishRun(std::int64_t run, bool succeeded) {
  Impl::Statement st(*impl_, std::string("UPDATE runs SET status = ?, finished_at = ") + kNow + " WHERE id = ?");
  st.bind(1, std::string(succeeded ? "succeeded" : "failed")).bind(2, run);
  st.step();
}

void RunJournal::writeStep(std::int64_t run, const JournalStep& s) {
  Impl::Statement st(*impl_, std::string("INSERT OR REPLACE INTO steps(run_id, idx, task, object, state, reason, "
                                         "attempts, plan, execution, world, completed_in_run, updated_at) "
                                         "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ") +
                                 kNow + ")");
  st.bind(1, run).bind(2, static_cast<std::int64_t>(s.index)).bind(3, s.task).bind(4, s.object);
  st.bind(5, std::string(toString(s.state))).bind(6, s.reason).bind(7, static_cast<std::int64_t>(s.attempts));
  st.bind(8, s.plan).bind(9, s.execution).bind(10, s.world).bind(11, s.completed_in_run);
  st.step();
}

std::vector<JournalRun> RunJournal::runs() const {
  Impl::Statement st(*impl_, std::string(kRunColumns) + "ORDER BY id");
  std::vector<JournalRun> out;
  while (st.step()) out.push_back(impl_->readRun(st.get()));
  return out;
}

std::vector<JournalStep> RunJournal::steps(std::int64_t run) const {
  Impl::Statement st(*impl_,
                     "SELECT idx, task, object, state, reason, attempts, plan, execution, world, completed_in_run, "
                     "updated_at FROM steps WHERE run_id = ? ORDER BY idx");
  st.bind(1, run);
  std::vector<JournalStep> out;
  while (st.step()) {
    JournalStep s;
    sqlite3_stmt* r = st.get();
    s.index = sqlite3_column_int(r, 0);
    s.task = text(r, 1);
    s.object = text(r, 2);
    try {
      s.state = stepStateFromString(text(r, 3));
    } catch (const JournalError& e) { throw JournalError(impl_->path + ": " + e.what()); }
    s.reason = text(r, 4);
    s.attempts = sqlite3_column_int(r, 5);
    s.plan = text(r, 6);
    s.execution = text(r, 7);
    s.world = text(r, 8);
    s.completed_in_run = optionalInt(r, 9);
    s.updated_at = text(r, 10);
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<JournalRun> RunJournal::newestInterruptedRun() const {
  Impl::Statement st(*impl_,
                     std::string(kRunColumns) + "WHERE status IN ('running', 'failed') ORDER BY id DESC LIMIT 1");
  if (!st.step()) return std::nullopt;
  return impl_->readRun(st.get());
}

std::string contentHash(const std::string& bytes) {
  // FNV-1a, 64 bit (offset basis and prime from the FNV reference,
  // http://www.isthe.com/chongo/tech/comp/fnv/).
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string scenarioContentHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JournalError(path + ": cannot read the scenario to hash it");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return contentHash(bytes.str());
}

}  // namespace tandem::behaviors

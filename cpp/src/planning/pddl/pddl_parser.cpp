// Parser of the supported PDDL subset into a LiftedTask (see read_task.hpp for the subset).

#include "actmap/errors.hpp"
#include "planning/pddl/lifted_task.hpp"
#include "planning/pddl/sexpr.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <unordered_map>
#include <utility>

namespace actmap::planning::pddl {

namespace {

using Names = std::unordered_map<std::string, int>;

/// Parses one file (domain or problem) into the shared LiftedTask.
class Parser {
  public:
    /// `poll` (may be empty) is called every poll_interval objects and init facts: a problem
    /// of millions of facts takes seconds to convert after it is read (sexpr.hpp).
    Parser(LiftedTask& task, std::string file, const std::function<void()>& poll = {})
        : task_(task), file_(std::move(file)), poll_(poll) {}

    /// Calls the poll every poll_interval calls.
    void tick() {
        if (poll_ && ++ticks_ % poll_interval == 0)
            poll_();
    }

    [[noreturn]] void fail(const SExpr& at, const std::string& msg) const {
        throw PddlError(file_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.col) +
                        ": " + msg);
    }

    void parse_domain(const SExpr& root);
    void parse_problem(const SExpr& root, const std::string& domain_name);

    std::string domain_name_;

  private:
    const std::string& head(const SExpr& e) const {
        static const std::string none;
        return e.is_list && !e.items.empty() && !e.items[0].is_list ? e.items[0].atom : none;
    }
    const SExpr& expect_list(const SExpr& e, const std::string& what) const {
        if (!e.is_list)
            fail(e, "expected " + what + " but found " + quoted(e.atom));
        return e;
    }
    const std::string& expect_name(const SExpr& e, const std::string& what) const {
        if (e.is_list)
            fail(e, "expected " + what + " but found a list");
        return e.atom;
    }
    std::string check_define(const SExpr& root, const std::string& kind);

    // Typed lists: names followed by "- type" or "- (either t...)".
    std::vector<std::pair<const SExpr*, std::vector<int>>>
    typed_list(const std::vector<SExpr>& items, size_t from, bool variables);
    int type_id(const SExpr& e) const;
    std::vector<int> type_ref(const SExpr& e) const;

    void parse_types(const SExpr& section);
    void parse_objects(const SExpr& section);
    void parse_predicates(const SExpr& section);
    void parse_functions(const SExpr& section);
    void parse_action(const SExpr& section);

    Atom parse_atom(const SExpr& e, const Names* vars) const;
    Term parse_term(const SExpr& e, const Names* vars) const;
    /// Calls visit(e, head) for each conjunct of `root` that is not an (and ...) or (), in text
    /// order; `what` names the expected kind in the error for a bare atom.
    template <class Visit>
    void for_each_conjunct(const SExpr& root, const char* what, Visit&& visit) const;
    void parse_condition(const SExpr& e, const Names* vars, Schema& out);
    void parse_effect(const SExpr& e, const Names& vars, Schema& out);
    void refuse_construct(const SExpr& e, const std::string& h, bool in_effect) const;

    LiftedTask& task_;
    std::string file_;
    std::function<void()> poll_;
    std::size_t ticks_ = 0;
};

// Name tables of one parse, shared by the domain and the problem parser (thread-local so that
// several tasks can be read in parallel threads).
struct ParseTables {
    Names types, objects, predicates, schemas;
    bool cost_effect_seen = false;
};
thread_local ParseTables* g_tables = nullptr;

std::string Parser::check_define(const SExpr& root, const std::string& kind) {
    if (!root.is_list || head(root) != "define")
        fail(root, "expected (define (" + kind + " NAME) ...)");
    if (root.items.size() < 2 || !root.items[1].is_list || head(root.items[1]) != kind ||
        root.items[1].items.size() != 2 || root.items[1].items[1].is_list)
        fail(root.items.size() < 2 ? root : root.items[1],
             "expected (" + kind + " NAME) after define");
    return root.items[1].items[1].atom;
}

int Parser::type_id(const SExpr& e) const {
    const std::string& name = expect_name(e, "a type name");
    auto it = g_tables->types.find(name);
    if (it == g_tables->types.end())
        fail(e, "unknown type " + quoted(name));
    return it->second;
}

std::vector<int> Parser::type_ref(const SExpr& e) const {
    if (!e.is_list)
        return {type_id(e)};
    if (head(e) != "either" || e.items.size() < 2)
        fail(e, "expected a type name or (either TYPE...)");
    std::vector<int> out;
    for (size_t i = 1; i < e.items.size(); ++i)
        out.push_back(type_id(e.items[i]));
    return out;
}

std::vector<std::pair<const SExpr*, std::vector<int>>>
Parser::typed_list(const std::vector<SExpr>& items, size_t from, bool variables) {
    std::vector<std::pair<const SExpr*, std::vector<int>>> out;
    size_t pending = out.size();
    for (size_t i = from; i < items.size(); ++i) {
        const SExpr& e = items[i];
        if (!e.is_list && e.atom == "-") {
            if (i + 1 >= items.size())
                fail(e, "expected a type after '-'");
            std::vector<int> types = type_ref(items[i + 1]);
            for (size_t k = pending; k < out.size(); ++k)
                out[k].second = types;
            pending = out.size();
            ++i;
            continue;
        }
        const std::string& name = expect_name(e, variables ? "a ?variable" : "a name");
        if (variables && (name.size() < 2 || name[0] != '?'))
            fail(e, "expected a ?variable but found " + quoted(name));
        out.push_back({&e, {0}});
    }
    return out;
}

void Parser::parse_types(const SExpr& section) {
    // Declare every name first (parents may be used before or without their own entry).
    auto declare = [&](const std::string& name) {
        if (g_tables->types.count(name))
            return;
        g_tables->types.emplace(name, static_cast<int>(task_.type_names.size()));
        task_.type_names.push_back(name);
        task_.type_parent.push_back(0);
    };
    const auto& items = section.items;
    for (size_t i = 1; i < items.size(); ++i) {
        if (items[i].is_list)
            fail(items[i], "expected a type name but found a list ((either ...) cannot be a "
                           "supertype here)");
        if (items[i].atom == "-") {
            if (i + 1 >= items.size())
                fail(items[i], "expected a type after '-'");
            if (items[i + 1].is_list)
                fail(items[i + 1], "(either ...) as a supertype is not supported");
            declare(items[i + 1].atom);
            ++i;
            continue;
        }
        declare(items[i].atom);
    }
    size_t pending = 1;
    for (size_t i = 1; i < items.size(); ++i) {
        if (items[i].atom == "-") {
            int parent = g_tables->types.at(items[i + 1].atom);
            for (size_t k = pending; k < i; ++k) {
                int child = g_tables->types.at(items[k].atom);
                if (child == 0)
                    fail(items[k], "type 'object' cannot have a supertype");
                task_.type_parent[child] = parent;
            }
            pending = i + 2;
            ++i;
        }
    }
    // Reject cycles in the hierarchy.
    for (size_t t = 0; t < task_.type_names.size(); ++t) {
        int cur = static_cast<int>(t);
        for (size_t steps = 0; cur > 0; ++steps) {
            if (steps > task_.type_names.size())
                fail(section, "cyclic type hierarchy involving " + quoted(task_.type_names[t]));
            cur = task_.type_parent[cur];
        }
    }
}

void Parser::parse_objects(const SExpr& section) {
    // A name declared twice (in :objects, or as a domain constant and a problem object) is
    // refused, as Fast Downward's translator does: merging the declarations would silently
    // give the object the union of both types.
    for (auto& [e, types] : typed_list(section.items, 1, false)) {
        tick();
        if (!e->atom.empty() && e->atom[0] == '?')
            fail(*e, "expected an object name but found the variable " + quoted(e->atom));
        if (g_tables->objects.count(e->atom))
            fail(*e, "object " + quoted(e->atom) + " declared twice (in :constants or :objects)");
        g_tables->objects.emplace(e->atom, static_cast<int>(task_.object_names.size()));
        task_.object_names.push_back(e->atom);
        task_.object_types.push_back(types);
    }
}

void Parser::parse_predicates(const SExpr& section) {
    for (size_t i = 1; i < section.items.size(); ++i) {
        const SExpr& p = expect_list(section.items[i], "a predicate (name ?args...)");
        if (p.items.empty())
            fail(p, "expected a predicate name");
        const std::string& name = expect_name(p.items[0], "a predicate name");
        if (g_tables->predicates.count(name))
            fail(p.items[0], "predicate " + quoted(name) + " declared twice");
        auto args = typed_list(p.items, 1, true);
        g_tables->predicates.emplace(name, static_cast<int>(task_.predicates.size()));
        task_.predicates.push_back({name, static_cast<int>(args.size())});
    }
}

void Parser::parse_functions(const SExpr& section) {
    // Only (total-cost) is meaningful to us; other declarations are harmless until used.
    for (size_t i = 1; i < section.items.size(); ++i) {
        const SExpr& f = section.items[i];
        if (!f.is_list && f.atom != "-" && f.atom != "number")
            fail(f, "expected a function declaration (name ?args...)");
    }
    task_.warnings.push_back(file_ + ": (:functions ...) read and ignored (unit cost)");
}

Term Parser::parse_term(const SExpr& e, const Names* vars) const {
    const std::string& name = expect_name(e, "a term");
    if (!name.empty() && name[0] == '?') {
        if (vars) {
            auto it = vars->find(name);
            if (it != vars->end())
                return Term{it->second, true};
        }
        fail(e, "unknown variable " + quoted(name));
    }
    auto it = g_tables->objects.find(name);
    if (it == g_tables->objects.end())
        fail(e, std::string(vars ? "undeclared constant " : "undeclared object ") + quoted(name));
    return Term{it->second, false};
}

Atom Parser::parse_atom(const SExpr& e, const Names* vars) const {
    if (!e.is_list || e.items.empty() || e.items[0].is_list)
        fail(e, "expected an atom (predicate args...)");
    const std::string& name = e.items[0].atom;
    auto it = g_tables->predicates.find(name);
    if (it == g_tables->predicates.end())
        fail(e.items[0], "unknown predicate " + quoted(name));
    Atom atom;
    atom.predicate = it->second;
    const int arity = task_.predicates[it->second].arity;
    if (static_cast<int>(e.items.size()) - 1 != arity)
        fail(e, "wrong arity for predicate " + quoted(name) + ": expected " +
                    std::to_string(arity) + " arguments, found " +
                    std::to_string(e.items.size() - 1));
    for (size_t i = 1; i < e.items.size(); ++i)
        atom.args.push_back(parse_term(e.items[i], vars));
    return atom;
}

void Parser::refuse_construct(const SExpr& e, const std::string& h, bool in_effect) const {
    static const std::unordered_map<std::string, std::string> what = {
        {"or", "disjunctive conditions (or)"},
        {"imply", "implications (imply)"},
        {"forall", "universal quantifiers (forall)"},
        {"exists", "existential quantifiers (exists)"},
        {"when", "conditional effects (when)"},
        {"<", "numeric conditions (<)"},
        {">", "numeric conditions (>)"},
        {"<=", "numeric conditions (<=)"},
        {">=", "numeric conditions (>=)"},
        {"increase", "numeric fluents (increase)"},
        {"decrease", "numeric fluents (decrease)"},
        {"assign", "numeric fluents (assign)"},
        {"scale-up", "numeric fluents (scale-up)"},
        {"scale-down", "numeric fluents (scale-down)"},
        {"preference", "preferences"},
        {"at", "timed literals (at)"},
        {"over", "durative conditions (over)"},
        // FOND and PPDDL domains (IPC uncertainty tracks) reuse classical files with these.
        {"oneof", "non-deterministic effects (oneof)"},
        {"probabilistic", "probabilistic effects (probabilistic)"},
    };
    auto it = what.find(h);
    // "at", "oneof" and "probabilistic" are also ordinary names a domain may give a predicate.
    const bool may_be_predicate = h == "at" || h == "oneof" || h == "probabilistic";
    if (it != what.end() && (!may_be_predicate || !g_tables->predicates.count(h)))
        fail(e, it->second + " not supported (STRIPS subset only)");
    (void)in_effect;
}

// Conditions and effects are walked with an explicit stack, not recursion: a conjunction nested
// as deep as the reader allows costs heap, not thread stack. Items are visited in text order.
template <class Visit>
void Parser::for_each_conjunct(const SExpr& root, const char* what, Visit&& visit) const {
    std::vector<const SExpr*> todo{&root};
    while (!todo.empty()) {
        const SExpr& e = *todo.back();
        todo.pop_back();
        if (!e.is_list)
            fail(e, std::string("expected ") + what + " but found " + quoted(e.atom));
        if (e.items.empty())
            continue; // "()" is the empty conjunction
        const std::string& h = head(e);
        if (h == "and") {
            for (size_t i = e.items.size(); i-- > 1;)
                todo.push_back(&e.items[i]);
            continue;
        }
        visit(e, h);
    }
}

void Parser::parse_condition(const SExpr& root, const Names* vars, Schema& out) {
    for_each_conjunct(root, "a condition", [&](const SExpr& e, const std::string& h) {
        if (h == "not") {
            if (e.items.size() != 2)
                fail(e, "expected (not ATOM)");
            const SExpr& inner = e.items[1];
            const std::string& ih = head(inner);
            if (ih == "=") {
                if (inner.items.size() != 3)
                    fail(inner, "expected (= TERM TERM)");
                out.neq.push_back(
                    {parse_term(inner.items[1], vars), parse_term(inner.items[2], vars)});
                return;
            }
            if (inner.is_list && !inner.items.empty() && !g_tables->predicates.count(ih)) {
                refuse_construct(inner, ih, false);
                if (ih == "and" || ih == "not")
                    fail(inner,
                         "negation of a compound formula not supported (STRIPS subset only)");
            }
            out.neg_pre.push_back(parse_atom(inner, vars));
            return;
        }
        if (h == "=") {
            if (e.items.size() != 3)
                fail(e, "expected (= TERM TERM)");
            out.eq.push_back({parse_term(e.items[1], vars), parse_term(e.items[2], vars)});
            return;
        }
        if (!g_tables->predicates.count(h))
            refuse_construct(e, h, false);
        out.pre.push_back(parse_atom(e, vars));
    });
}

void Parser::parse_effect(const SExpr& root, const Names& vars, Schema& out) {
    for_each_conjunct(root, "an effect", [&](const SExpr& e, const std::string& h) {
        if (h == "not") {
            if (e.items.size() != 2)
                fail(e, "expected (not ATOM)");
            const std::string& ih = head(e.items[1]);
            if (e.items[1].is_list && !g_tables->predicates.count(ih))
                refuse_construct(e.items[1], ih, true);
            out.del.push_back(parse_atom(e.items[1], &vars));
            return;
        }
        if (h == "increase" && e.items.size() == 3 && e.items[1].is_list &&
            e.items[1].items.size() == 1 && head(e.items[1]) == "total-cost") {
            g_tables->cost_effect_seen = true; // action costs: read, ignored (unit cost)
            return;
        }
        if (!g_tables->predicates.count(h))
            refuse_construct(e, h, true);
        out.add.push_back(parse_atom(e, &vars));
    });
}

void Parser::parse_action(const SExpr& section) {
    if (section.items.size() < 2 || section.items[1].is_list)
        fail(section, "expected (:action NAME ...)");
    Schema schema;
    schema.name = section.items[1].atom;
    if (g_tables->schemas.count(schema.name))
        fail(section.items[1], "action " + quoted(schema.name) + " declared twice");
    Names vars;
    const SExpr* pre = nullptr;
    const SExpr* eff = nullptr;
    for (size_t i = 2; i < section.items.size(); i += 2) {
        const SExpr& key = section.items[i];
        if (key.is_list || i + 1 >= section.items.size())
            fail(key, "expected ':parameters', ':precondition' or ':effect' followed by a value");
        const SExpr& value = section.items[i + 1];
        if (key.atom == ":parameters") {
            expect_list(value, "a parameter list");
            for (auto& [v, types] : typed_list(value.items, 0, true)) {
                if (vars.count(v->atom))
                    fail(*v, "parameter " + quoted(v->atom) + " declared twice");
                vars.emplace(v->atom, static_cast<int>(schema.params.size()));
                schema.params.push_back({v->atom, types});
            }
        } else if (key.atom == ":precondition") {
            pre = &value;
        } else if (key.atom == ":effect") {
            eff = &value;
        } else {
            fail(key, "unknown action key " + quoted(key.atom));
        }
    }
    if (pre)
        parse_condition(*pre, &vars, schema);
    if (eff)
        parse_effect(*eff, vars, schema);
    g_tables->schemas.emplace(schema.name, static_cast<int>(task_.schemas.size()));
    task_.schemas.push_back(std::move(schema));
}

void Parser::parse_domain(const SExpr& root) {
    domain_name_ = check_define(root, "domain");
    for (size_t i = 2; i < root.items.size(); ++i) {
        const SExpr& s = expect_list(root.items[i], "a domain section (:keyword ...)");
        const std::string& h = head(s);
        if (h == ":requirements") {
            for (size_t k = 1; k < s.items.size(); ++k)
                expect_name(s.items[k], "a requirement keyword");
        } else if (h == ":types") {
            parse_types(s);
        } else if (h == ":constants") {
            parse_objects(s);
        } else if (h == ":predicates") {
            parse_predicates(s);
        } else if (h == ":functions") {
            parse_functions(s);
        } else if (h == ":action") {
            parse_action(s);
        } else if (h == ":derived") {
            fail(s, "derived predicates (:derived) not supported (STRIPS subset only)");
        } else if (h == ":durative-action") {
            fail(s, "durative actions (:durative-action) not supported (STRIPS subset only)");
        } else if (h == ":constraints") {
            fail(s, "constraints (:constraints) not supported (STRIPS subset only)");
        } else {
            fail(s, "unknown domain section " + quoted(h.empty() ? std::string("()") : h));
        }
    }
}

void Parser::parse_problem(const SExpr& root, const std::string& domain_name) {
    check_define(root, "problem");
    bool seen_domain = false, seen_init = false, seen_goal = false;
    for (size_t i = 2; i < root.items.size(); ++i) {
        const SExpr& s = expect_list(root.items[i], "a problem section (:keyword ...)");
        const std::string& h = head(s);
        if (h == ":domain") {
            if (s.items.size() != 2 || s.items[1].is_list)
                fail(s, "expected (:domain NAME)");
            if (seen_domain)
                fail(s, "(:domain ...) given twice");
            seen_domain = true;
            if (s.items[1].atom != domain_name)
                fail(s.items[1], "the problem is for domain " + quoted(s.items[1].atom) +
                                     " but the domain given is " + quoted(domain_name));
        } else if (h == ":requirements") {
        } else if (h == ":objects") {
            parse_objects(s);
        } else if (h == ":init") {
            if (seen_init)
                fail(s, "(:init ...) given twice");
            seen_init = true;
            for (size_t k = 1; k < s.items.size(); ++k) {
                tick();
                const SExpr& a = s.items[k];
                if (head(a) == "=") {
                    if (a.items.size() == 3 && a.items[1].is_list)
                        continue; // a function value, e.g. (= (total-cost) 0): ignored
                    fail(a, "expected (= (FUNCTION ...) NUMBER)");
                }
                if (head(a) == "not")
                    fail(a, "negative literals in :init are not allowed (closed world)");
                if (a.is_list && !a.items.empty() && !g_tables->predicates.count(head(a)))
                    refuse_construct(a, head(a), false);
                task_.init.push_back(parse_atom(a, nullptr));
            }
        } else if (h == ":goal") {
            if (seen_goal)
                fail(s, "(:goal ...) given twice");
            seen_goal = true;
            if (s.items.size() != 2)
                fail(s, "expected (:goal CONDITION)");
            Schema goal;
            parse_condition(s.items[1], nullptr, goal);
            task_.goal = std::move(goal.pre);
            task_.negative_goal = std::move(goal.neg_pre);
            for (auto& [a, b] : goal.eq)
                if (a.index != b.index)
                    task_.goal_impossible = true;
            for (auto& [a, b] : goal.neq)
                if (a.index == b.index)
                    task_.goal_impossible = true;
        } else if (h == ":metric") {
            task_.warnings.push_back(file_ + ": (:metric ...) read and ignored (unit cost)");
        } else if (h == ":constraints") {
            fail(s, "constraints (:constraints) not supported (STRIPS subset only)");
        } else {
            fail(s, "unknown problem section " + quoted(h.empty() ? std::string("()") : h));
        }
    }
    // Both are required: without (:domain ...) nothing ties the problem to this domain, and a
    // missing goal would make the empty plan a "solution" of whatever was meant.
    if (!seen_domain)
        fail(root, "the problem has no (:domain NAME)");
    if (!seen_goal)
        fail(root, "the problem has no (:goal ...)");
}

} // namespace

LiftedTask parse_lifted_task(const PddlSource& domain, const PddlSource& problem,
                             const std::function<void()>& poll) {
    LiftedTask task;
    ParseTables tables;
    g_tables = &tables;
    struct Reset {
        ~Reset() { g_tables = nullptr; }
    } reset;
    task.type_names.push_back("object");
    task.type_parent.push_back(-1);
    tables.types.emplace("object", 0);

    SExpr droot = read_sexpr(domain.text, domain.name, poll);
    Parser dparser(task, domain.name);
    dparser.parse_domain(droot);
    if (poll)
        poll();
    SExpr proot = read_sexpr(problem.text, problem.name, poll);
    if (poll)
        poll();
    Parser pparser(task, problem.name, poll);
    pparser.parse_problem(proot, dparser.domain_name_);
    if (poll)
        poll();
    if (tables.cost_effect_seen)
        task.warnings.push_back(domain.name +
                                ": (increase (total-cost) ...) effects ignored (unit cost)");
    return task;
}

} // namespace actmap::planning::pddl

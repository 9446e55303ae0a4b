//===- EventGraphLowering.cpp - 'eventgraph' to the runtime's API ---------===//
//
// The construct is read from the significant tokens (comments and
// directives left out) and lowered by edits around the text the user wrote:
// guards, instant bodies, the expressions of ode(...), kinematic(...),
// stepped(...) and graph(...), and the parameters stay verbatim, so Clang's
// messages about them point at their own line and column. Only the words
// of the construct itself are replaced.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Prepass/EventGraphLowering.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/Scopes.h"
#include "ocepp/Prepass/SignificantTokens.h"

#include "llvm/ADT/StringSwitch.h"

#include <memory>
#include <optional>

namespace ocepp {

const char *behaviorKindName(BehaviorKind K) {
  switch (K) {
  case BehaviorKind::Ode:
    return "ode";
  case BehaviorKind::Instant:
    return "instant";
  case BehaviorKind::Kinematic:
    return "kinematic";
  case BehaviorKind::Stepped:
    return "stepped";
  case BehaviorKind::Graph:
    return "graph";
  }
  return "ode";
}

namespace {

constexpr unsigned None = ~0u;

/// What the lowered guard and instant bodies declare from the clock.
constexpr const char *TimeDeclarations =
    "[[maybe_unused]] const double t = oce_clock.Global; [[maybe_unused]] "
    "const double local_t = oce_clock.Local; ";

/// A graph of more items than this is lowered in chunks of ChunkItems
/// items, each chunk a member function of its own, and its units are
/// members: g++'s time on one function of N statements with N lambdas
/// grows faster than N (docs/performance.md, "Through ocepp").
constexpr unsigned ChunkedAbove = 256;
constexpr unsigned ChunkItems = 100;

/// The words of the construct, which cannot name a behavior.
bool isEventGraphWord(llvm::StringRef W) {
  return W == "behavior" || W == "start" || W == "stop" || W == "when" ||
         W == "zeno" || W == "eventgraph";
}

/// Words that cannot be a parameter's name (they name its type).
bool isTypeWord(llvm::StringRef W) {
  return llvm::StringSwitch<bool>(W)
      .Cases("int", "double", "float", "char", "bool", "short", "long", true)
      .Cases("unsigned", "signed", "void", "auto", "const", "volatile", true)
      .Cases("wchar_t", "char8_t", "char16_t", "char32_t", "struct", true)
      .Cases("class", "typename", "decltype", "enum", true)
      .Default(false);
}

/// The public names of ::oce::EventGraph (and Behavior) that a member of
/// the generated class would hide.
bool isEventGraphMember(llvm::StringRef W) {
  return llvm::StringSwitch<bool>(W)
      .Cases("addUnit", "start", "stop", "transition", "onZeno", true)
      .Cases("connect", "validate", "options", "onEvent", "simulate", true)
      .Cases("events", "statistics", "current", "stopped", "time", true)
      .Cases("kind", "enter", "step", "setState", "truncate", true)
      .Cases("resume", "completed", "name", "instant", "startTime", true)
      .Cases("localTime", "clock", true)
      .Default(false);
}

/// A part of a guard, over the significant tokens [B, E).
struct GuardNode {
  enum Kind { Or, And, Not, Paren, Compare, Flag } K = Flag;
  enum Side { Less, Greater, Equal } Cmp = Less; ///< < <=, > >=, ==
  unsigned B = 0, E = 0;
  unsigned Op = 0, OpLen = 0; ///< the operator's tokens
  bool HasComparison = false; ///< a comparison is in it (a crossing)
  std::unique_ptr<GuardNode> L, R;
};

/// A transition as read, before its names are looked up.
struct PendingTransition {
  EventGraphTransition T;
  std::string FromName, ToName;
  unsigned FromOffset = 0;
};

struct Parameter {
  std::string Name;
  unsigned NameAt = 0; ///< position of its name
  bool HasDefault = false;
};

class Lowerer : ConstructLowerer {
public:
  Lowerer(const SourceFile &File, llvm::ArrayRef<Token> Tokens, Rewriter &Edits,
          DiagnosticSink &Diags, std::vector<EventGraphDecl> &Graphs,
          std::vector<GuardComparison> &Comparisons)
      : ConstructLowerer(File, Tokens, Edits, Diags), Graphs(Graphs),
        Comparisons(Comparisons) {}

  void run() {
    if (declaresWord("eventgraph"))
      return;
    bool Lowered = false;
    for (unsigned P = 0; P < Sig.size(); ++P) {
      if (!word(P, "eventgraph") || !startsDeclaration(P))
        continue;
      unsigned Last = lowerGraph(P);
      if (Last != P) {
        Lowered = true;
        P = Last;
      }
    }
    if (Lowered)
      includeFirst(EventGraphHeader);
  }

private:
  //===--- The graph ---------------------------------------------------===//

  /// Lowers the eventgraph whose keyword is at \p P; returns the position
  /// of its last token, or \p P when this is plain C++.
  unsigned lowerGraph(unsigned P) {
    unsigned NameP = P + 1;
    if (!isWord(NameP))
      return P; // 'eventgraph = 1', 'eventgraph(x)': C++
    if (punct(NameP + 1, '{') &&
        (word(NameP + 2, "behavior") || word(NameP + 2, "start"))) {
      report(DiagID::err_eg_expected_paren, end(NameP), {spell(NameP).str()});
      Closing C = close(NameP + 1, static_cast<unsigned>(Sig.size()));
      return C.Ok ? C.At : static_cast<unsigned>(Sig.size()) - 1;
    }
    unsigned LP = NameP + 1;
    if (reportTruncatedHead(LP, "eventgraph '" + spell(NameP).str() + "'",
                            "the graph's parameters"))
      return static_cast<unsigned>(Sig.size()) - 1;
    if (!punct(LP, '('))
      return P;
    Closing PC = close(LP, static_cast<unsigned>(Sig.size()));
    if (leftOpen(LP, PC)) {
      // 'eventgraph A(B x {...}': A's '(' was left open (the ')' that
      // closes it, if any, is another construct's).
      report(DiagID::err_eg_unbalanced, begin(LP), {"(", spell(NameP).str()});
      return P;
    }
    if (!PC.Ok || !punct(PC.At + 1, '{'))
      return P; // 'eventgraph make(int);': a function's declaration
    unsigned RP = PC.At, LB = RP + 1;
    unsigned ErrorsBefore = Diags.errorCount();

    EventGraphDecl G;
    G.Name = spell(NameP).str();
    G.Offset = begin(NameP);
    G.Parameters = normalized(LP + 1, RP);

    Closing BC = close(LB, static_cast<unsigned>(Sig.size()));
    if (!BC.Ok) {
      if (BC.At == Sig.size()) {
        report(DiagID::err_eg_unclosed, File.size(), {G.Name});
        report(DiagID::note_eg_opened, begin(LB), {"{"});
      } else if (BC.Opener == LB) {
        report(DiagID::err_eg_unbalanced, begin(BC.At),
               {spell(BC.At).str(), G.Name});
      } else {
        report(DiagID::err_eg_unbalanced, begin(BC.Opener),
               {spell(BC.Opener).str(), G.Name});
      }
      return static_cast<unsigned>(Sig.size()) - 1;
    }
    unsigned RB = BC.At;
    // A graph or a constraint declared in a guard, an instant body or a
    // behavior's expression would reach Clang as it is (or as a local
    // class, which cannot hold a constraint's member template).
    std::string Nested;
    unsigned NestedP = constructHead(LB + 1, RB, Nested);
    if (NestedP != RB) {
      report(DiagID::err_eg_nested_construct, begin(NestedP), {Nested, G.Name});
      return RB;
    }
    // Directives between items would hide items from the checks; inside an
    // item's brackets (an instant body) they are the user's C++.
    int Depth = 0; // after token Q, inside the body
    for (unsigned Q = LB; Q < RB; ++Q) {
      if (Q > LB && isOpener(Q))
        ++Depth;
      else if (Q > LB && (punct(Q, ')') || punct(Q, ']') || punct(Q, '}')))
        --Depth;
      if (Depth != 0)
        continue;
      for (unsigned I = Sig[Q] + 1; I < Sig[Q + 1]; ++I)
        if (Tokens[I].InDirective) {
          report(DiagID::err_eg_directive, Tokens[I].Begin, {G.Name});
          return RB;
        }
    }

    std::vector<Parameter> Params;
    std::vector<unsigned> Commas;
    readParameters(G, LP, RP, Params, Commas);

    // class Name : public ::oce::EventGraph { <parameters as members>;
    //   public: Name(...) : ... { oce_build(); }
    //   private: void oce_build() { <units and transitions> } };
    // A big graph's oce_build() calls oce_build_1(), ... in order, each
    // with ChunkItems items, and its units are members (pointers) set by
    // them, so that no function is big.
    replace(begin(P), end(LP) - begin(P),
            "class " + G.Name + " : public ::oce::EventGraph { ");
    for (unsigned C : Commas)
      replace(begin(C), 1, ";");
    Chunked = countItems(LB, RB) > ChunkedAbove;
    unsigned Chunks = 1, InChunk = 0;

    std::vector<PendingTransition> Pending;
    unsigned Q = LB + 1;
    while (Q < RB) {
      if (punct(Q, ';')) {
        ++Q;
        continue;
      }
      if (Chunked && InChunk++ == ChunkItems) {
        InChunk = 1;
        insert(begin(Q),
               "} void oce_build_" + std::to_string(++Chunks) + "() { ");
      }
      if (word(Q, "behavior"))
        Q = readBehavior(G, Q, RB);
      else if (word(Q, "start"))
        Q = readStart(G, Q, RB, Pending);
      else if (isWord(Q) && (word(Q + 1, "when") || punct(Q + 1, '-') ||
                             (isWord(Q + 1) && punct(Q + 2, ';'))))
        Q = readTransition(G, Q, RB, Pending);
      else {
        report(DiagID::err_eg_expected_item, begin(Q), {G.Name});
        Q = skipItem(Q, RB);
      }
    }
    std::string Head = Params.empty() ? "" : "; ";
    Head += "public: " + constructors(G.Name, Params) +
            "private: void oce_build() {";
    std::string Tail = "} };";
    if (Chunked) {
      Head += " ";
      for (unsigned I = 1; I <= Chunks; ++I)
        Head += "oce_build_" + std::to_string(I) + "(); ";
      Head += "} void oce_build_1() {";
      Tail = "} ";
      for (const EventGraphUnit &U : G.Units)
        Tail += "::oce::EventUnit *oce_unit_" + U.Name + " = nullptr; ";
      Tail += "};";
    }
    replace(begin(RP), end(LB) - begin(RP), Head);
    replace(begin(RB), 1, Tail);
    Chunked = false;
    resolve(G, Pending);
    if (EditFailed && Diags.errorCount() == ErrorsBefore)
      report(DiagID::err_eg_internal, G.Offset, {G.Name});
    EditFailed = false;
    if (Diags.errorCount() == ErrorsBefore)
      checkEventGraph(File, G, Diags);
    Graphs.push_back(std::move(G));
    return RB;
  }

  /// The items of the body (LB, RB): its ';' outside brackets.
  unsigned countItems(unsigned LB, unsigned RB) const {
    unsigned N = 0;
    for (unsigned Q = LB + 1; Q < RB;)
      if (punct(Q, ';')) {
        ++N;
        ++Q;
      } else {
        Q = skip(Q, RB);
      }
    return N;
  }

  /// A unit's name in the lowered text: a local reference, or in a
  /// chunked graph a member pointer.
  std::string unitRef(const std::string &Name) const {
    return (Chunked ? "*oce_unit_" : "oce_unit_") + Name;
  }

  /// The parameters become members: their names are needed, and the
  /// commas between them become ';'.
  void readParameters(const EventGraphDecl &G, unsigned LP, unsigned RP,
                      std::vector<Parameter> &Params,
                      std::vector<unsigned> &Commas) {
    if (RP == LP + 1 || (RP == LP + 2 && word(LP + 1, "void")))
      return;
    unsigned Start = LP + 1, Eq = None;
    int Angles = 0;
    bool SeenDefault = false;
    for (unsigned Q = LP + 1; Q <= RP;) {
      if (Q == RP || (punct(Q, ',') && Angles == 0)) {
        unsigned Index = static_cast<unsigned>(Params.size()) + 1;
        unsigned NameEnd = Eq == None ? Q : Eq;
        Parameter Par;
        Par.HasDefault = Eq != None;
        bool Named = NameEnd > Start + 1 && isWord(NameEnd - 1) &&
                     !isTypeWord(spell(NameEnd - 1));
        if (Named) {
          Named = false;
          for (unsigned K = Start; K + 1 < NameEnd; ++K)
            if (!word(K, "const") && !word(K, "volatile") && !punct(K, '&') &&
                !punct(K, '*'))
              Named = true;
        }
        if (!Named) {
          report(DiagID::err_eg_param_name, Start < Q ? begin(Start) : begin(Q),
                 {std::to_string(Index), G.Name});
        } else {
          Par.NameAt = NameEnd - 1;
          Par.Name = spell(Par.NameAt).str();
          checkParameterName(G, Par);
          // A reference member bound to a default's temporary would dangle.
          bool Reference = false;
          int Args = 0; // template arguments: their '&' is not the member's
          for (unsigned K = Start; K < Par.NameAt; ++K)
            if (isOpener(K))
              K = skip(K, Par.NameAt) - 1;
            else if (punct(K, '<') && K > Start && isWord(K - 1))
              ++Args;
            else if (punct(K, '>') && Args > 0)
              --Args;
            else if (punct(K, '&') && Args == 0)
              Reference = true;
          if (Reference && Par.HasDefault)
            report(DiagID::err_eg_param_reference_default, begin(Eq),
                   {Par.Name, G.Name});
          if (SeenDefault && !Par.HasDefault)
            report(DiagID::err_eg_param_default, begin(Par.NameAt),
                   {Par.Name, G.Name});
        }
        SeenDefault = SeenDefault || Par.HasDefault;
        Params.push_back(Par);
        if (Q < RP)
          Commas.push_back(Q);
        Start = Q + 1;
        Eq = None;
        Angles = 0;
        if (Q == RP)
          break;
        ++Q;
        continue;
      }
      if (isOpener(Q)) {
        Q = skip(Q, RP);
        continue;
      }
      if (Eq == None) {
        if (punct(Q, '<') && Q > Start && isWord(Q - 1))
          ++Angles;
        else if (punct(Q, '>') && Angles > 0)
          --Angles;
        else if (Angles == 0 && isAssign(Q))
          Eq = Q;
      }
      ++Q;
    }
  }

  void checkParameterName(const EventGraphDecl &G, const Parameter &P) {
    std::string What;
    if (P.Name == "t" || P.Name == "local_t")
      What = "the time '" + P.Name + "' of guards and instant bodies";
    else if (isEventGraphMember(P.Name))
      What = "'oce::EventGraph::" + P.Name + "'";
    else if (llvm::StringRef(P.Name).startswith("oce_"))
      What = "the names ocepp gives its own (oce_...)";
    else if (P.Name == G.Name)
      What = "the eventgraph's own name";
    if (!What.empty())
      report(DiagID::err_eg_param_reserved, begin(P.NameAt),
             {P.Name, G.Name, What});
  }

  /// One constructor per number of arguments the parameters' defaults
  /// allow; a parameter left out keeps its default (its member's
  /// initializer, the text as written).
  static std::string constructors(const std::string &Name,
                                  const std::vector<Parameter> &Params) {
    size_t First = Params.size();
    for (size_t I = 0; I < Params.size(); ++I)
      if (Params[I].HasDefault) {
        First = I;
        break;
      }
    std::string S;
    for (size_t Arity = First; Arity <= Params.size(); ++Arity) {
      if (Arity > 0)
        S += "explicit ";
      S += Name + "(";
      for (size_t I = 0; I < Arity; ++I)
        S += (I ? ", decltype(" : "decltype(") + Params[I].Name + ") oce_p_" +
             Params[I].Name;
      S += ") : ::oce::EventGraph(\"" + Name + "\")";
      for (size_t I = 0; I < Arity; ++I)
        S += ", " + Params[I].Name + "(static_cast<decltype(" + Params[I].Name +
             ") &&>(oce_p_" + Params[I].Name + "))";
      S += " { oce_build(); } ";
    }
    return S;
  }

  //===--- Items -------------------------------------------------------===//

  bool startsItem(unsigned Q) const {
    return word(Q, "behavior") || word(Q, "start") ||
           (isWord(Q) && (word(Q + 1, "when") || arrow(Q + 1)));
  }

  /// Past the next ';' of the body (or to its end).
  unsigned skipItem(unsigned Q, unsigned End) const {
    while (Q < End && !punct(Q, ';'))
      Q = skip(Q, End);
    return Q < End ? Q + 1 : End;
  }

  /// After an item that lacks its ';': go on at the next item.
  unsigned missingSemi(unsigned Last, unsigned End, const std::string &What) {
    report(DiagID::err_eg_expected_semi, end(Last), {What});
    return startsItem(Last + 1) ? Last + 1 : skipItem(Last + 1, End);
  }

  /// The arguments of a bracket group (Open, Close), split at its commas.
  unsigned readBehavior(EventGraphDecl &G, unsigned Q, unsigned End) {
    unsigned NameP = Q + 1;
    if (NameP >= End || !isWord(NameP)) {
      report(DiagID::err_eg_behavior_name, NameP < End ? begin(NameP) : end(Q),
             {});
      return skipItem(Q, End);
    }
    std::string Name = spell(NameP).str();
    if (isEventGraphWord(Name)) {
      report(DiagID::err_eg_reserved_name, begin(NameP), {Name});
      return skipItem(Q, End);
    }
    EventGraphUnit U;
    U.Name = Name;
    U.Offset = begin(NameP);
    // Registered even when its form is wrong: no cascade of "unknown
    // behavior" errors.
    bool Duplicate = false;
    for (const EventGraphUnit &Other : G.Units)
      if (Other.Name == Name) {
        report(DiagID::err_eg_duplicate_behavior, U.Offset, {Name, G.Name});
        report(DiagID::note_eg_first, Other.Offset, {});
        Duplicate = true;
        break;
      }
    size_t UnitIndex = G.Units.size();
    if (!Duplicate)
      G.Units.push_back(U);

    unsigned Eq = NameP + 1;
    if (Eq >= End || !isAssign(Eq)) {
      report(DiagID::err_eg_expected_equal, end(NameP), {Name});
      return skipItem(Q, End);
    }
    unsigned FormP = Eq + 1;
    std::optional<BehaviorKind> Kind;
    if (FormP < End && isWord(FormP))
      Kind = llvm::StringSwitch<std::optional<BehaviorKind>>(spell(FormP))
                 .Case("ode", BehaviorKind::Ode)
                 .Case("instant", BehaviorKind::Instant)
                 .Case("kinematic", BehaviorKind::Kinematic)
                 .Case("stepped", BehaviorKind::Stepped)
                 .Case("graph", BehaviorKind::Graph)
                 .Default(std::nullopt);
    if (!Kind) {
      report(DiagID::err_eg_unknown_form, FormP < End ? begin(FormP) : end(Eq),
             {Name});
      return skipItem(Q, End);
    }
    if (!Duplicate)
      G.Units[UnitIndex].Kind = *Kind;
    std::string Form = spell(FormP).str();
    unsigned Open = FormP + 1;
    bool Instant = *Kind == BehaviorKind::Instant;
    const char *Usage = "";
    size_t MinArgs = 1, MaxArgs = 1;
    switch (*Kind) {
    case BehaviorKind::Ode:
      Usage = "a model in parentheses: ode(model)";
      break;
    case BehaviorKind::Instant:
      Usage = "a body in braces: instant { ... }";
      break;
    case BehaviorKind::Kinematic:
      Usage = "a script and an optional sample step: kinematic(script[, step])";
      MaxArgs = 2;
      break;
    case BehaviorKind::Stepped:
      Usage = "a stepper, a step and the objects it moves: stepped(stepper, "
              "step, {&a, &b})";
      MinArgs = MaxArgs = 3;
      break;
    case BehaviorKind::Graph:
      Usage = "an event graph in parentheses: graph(Other(arguments))";
      break;
    }
    if (Open >= End || !punct(Open, Instant ? '{' : '(')) {
      report(DiagID::err_eg_form_args, Open < End ? begin(Open) : end(FormP),
             {Form, Usage});
      return skipItem(Q, End);
    }
    Closing C = close(Open, End);
    if (!C.Ok)
      return End; // the body's brackets were checked: not reached
    unsigned CloseP = C.At;
    std::vector<std::pair<unsigned, unsigned>> Args;
    if (!Instant) {
      Args = arguments(Open, CloseP);
      bool Empty = false;
      for (const auto &A : Args)
        Empty = Empty || A.first == A.second;
      if (Empty || Args.size() < MinArgs || Args.size() > MaxArgs) {
        report(DiagID::err_eg_form_args, begin(Open), {Form, Usage});
        return punct(CloseP + 1, ';') ? CloseP + 2 : skipItem(CloseP + 1, End);
      }
    }
    unsigned Semi = CloseP + 1;
    if (!punct(Semi, ';'))
      return missingSemi(CloseP, End, "behavior '" + Name + "'");

    std::string Unit = "oce_unit_" + Name, Quoted = "\"" + Name + "\"";
    std::string Add =
        Chunked ? Unit + " = &" : "::oce::EventUnit &" + Unit + " = ";
    Add += "::oce::EventGraph::addUnit(" + Quoted;
    unsigned From = begin(Q), Tail = begin(CloseP),
             TailLength = end(Semi) - begin(CloseP);
    switch (*Kind) {
    case BehaviorKind::Ode:
      replace(From, end(Open) - From,
              "::oce::OdeModel oce_model_" + Name + " = ");
      replace(Tail, TailLength,
              "; " + Add + ", ::std::make_unique<::oce::OdeBehavior>(" +
                  Quoted + ", ::std::move(oce_model_" + Name + ")));");
      break;
    case BehaviorKind::Instant:
      replace(From, end(Open) - From,
              Add + ", ::std::make_unique<::oce::InstantBehavior>(" + Quoted +
                  ", ::oce::lowered<void>([&](const ::oce::Clock &oce_clock) "
                  "{ " +
                  TimeDeclarations);
      replace(Tail, TailLength, "})));");
      break;
    case BehaviorKind::Kinematic: {
      bool Step = Args.size() == 2;
      replace(From, end(Open) - From,
              "::oce::KinematicBehavior::Script oce_script_" + Name + " = ");
      if (Step)
        replace(begin(Args[0].second), 1,
                "; const double oce_step_" + Name + " = ::oce::guard_value(");
      replace(Tail, TailLength,
              std::string(Step ? ")" : "") + "; " + Add +
                  ", ::std::make_unique<::oce::KinematicBehavior>(" + Quoted +
                  ", ::std::move(oce_script_" + Name + ")" +
                  (Step ? ", oce_step_" + Name : std::string()) + "));");
      break;
    }
    case BehaviorKind::Stepped:
      replace(From, end(Open) - From,
              "::oce::SteppedBehavior::Stepper oce_stepper_" + Name + " = ");
      replace(begin(Args[0].second), 1,
              "; const double oce_step_" + Name + " = ::oce::guard_value(");
      replace(begin(Args[1].second), 1,
              "); ::std::vector<::oce::OCE_Object *> oce_objects_" + Name +
                  " = ");
      replace(Tail, TailLength,
              "; " + Add + ", ::std::make_unique<::oce::SteppedBehavior>(" +
                  Quoted + ", ::std::move(oce_stepper_" + Name +
                  "), oce_step_" + Name + ", ::std::move(oce_objects_" + Name +
                  ")));");
      break;
    case BehaviorKind::Graph:
      replace(From, end(Open) - From,
              Add + ", ::std::unique_ptr<::oce::Behavior>(static_cast<"
                    "::oce::EventGraph *>(new auto(");
      replace(Tail, TailLength, "))));");
      break;
    }
    return Semi + 1;
  }

  unsigned readStart(EventGraphDecl &G, unsigned Q, unsigned End,
                     std::vector<PendingTransition> &Pending) {
    if (word(Q + 1, "when")) {
      report(DiagID::err_eg_start_guard, begin(Q + 1), {});
      return skipItem(Q, End);
    }
    if (!arrow(Q + 1)) {
      report(DiagID::err_eg_expected_arrow, end(Q), {"after 'start'"});
      return skipItem(Q, End);
    }
    unsigned To = Q + 3;
    if (To >= End || !isWord(To)) {
      report(DiagID::err_eg_expected_target, To < End ? begin(To) : end(Q + 2),
             {});
      return skipItem(Q, End);
    }
    if (word(To, "stop")) {
      report(DiagID::err_eg_start_stop, begin(To), {});
      return skipItem(Q, End);
    }
    if (word(To, "start")) {
      report(DiagID::err_eg_to_start, begin(To), {});
      return skipItem(Q, End);
    }
    for (const PendingTransition &P : Pending)
      if (P.T.K == EventGraphTransition::Start) {
        report(DiagID::err_eg_second_start, begin(Q), {G.Name});
        report(DiagID::note_eg_first, P.T.Offset, {});
        return skipItem(Q, End);
      }
    PendingTransition P;
    P.T.K = EventGraphTransition::Start;
    P.T.From = EventGraphTransition::StartUnit;
    P.T.Offset = begin(Q);
    P.T.ToOffset = begin(To);
    P.ToName = spell(To).str();
    unsigned Semi = To + 1;
    if (!punct(Semi, ';'))
      return missingSemi(To, End, "the start");
    replace(begin(Q), end(Semi) - begin(Q),
            "::oce::EventGraph::start(" + unitRef(P.ToName) + ");");
    Pending.push_back(std::move(P));
    return Semi + 1;
  }

  unsigned readTransition(EventGraphDecl &G, unsigned Q, unsigned End,
                          std::vector<PendingTransition> &Pending) {
    PendingTransition P;
    P.FromName = spell(Q).str();
    P.FromOffset = begin(Q);
    P.T.Offset = begin(Q);
    bool Bad = false;
    if (P.FromName == "stop") {
      report(DiagID::err_eg_from_stop, begin(Q), {});
      Bad = true;
    }
    unsigned A = Q + 1; // where '->' should be
    unsigned GuardB = None, GuardE = None;
    if (word(Q + 1, "when")) {
      if (word(Q + 2, "zeno")) {
        P.T.K = EventGraphTransition::Zeno;
        A = Q + 3;
      } else if (punct(Q + 2, '(')) {
        Closing C = close(Q + 2, End);
        if (!C.Ok)
          return End; // the body's brackets were checked: not reached
        GuardB = Q + 3;
        GuardE = C.At;
        if (GuardB == GuardE) {
          report(DiagID::err_eg_empty_guard, begin(C.At), {});
          return skipItem(Q, End);
        }
        P.T.K = EventGraphTransition::Guarded;
        P.T.Guard = normalized(GuardB, GuardE);
        A = C.At + 1;
      } else {
        report(DiagID::err_eg_expected_guard,
               Q + 2 < End ? begin(Q + 2) : end(Q + 1), {});
        return skipItem(Q, End);
      }
    } else {
      P.T.K = EventGraphTransition::Always;
    }
    if (!arrow(A)) {
      std::string After = P.T.K == EventGraphTransition::Guarded ? "the guard"
                          : P.T.K == EventGraphTransition::Zeno
                              ? "'zeno'"
                              : "'" + P.FromName + "'";
      if (P.T.K == EventGraphTransition::Always)
        After = "or 'when' after " + After;
      else
        After = "after " + After;
      report(DiagID::err_eg_expected_arrow, end(A - 1), {After});
      return skipItem(Q, End);
    }
    unsigned To = A + 2;
    if (To >= End || !isWord(To)) {
      report(DiagID::err_eg_expected_target, To < End ? begin(To) : end(A + 1),
             {});
      return skipItem(Q, End);
    }
    if (word(To, "start")) {
      report(DiagID::err_eg_to_start, begin(To), {});
      return skipItem(Q, End);
    }
    P.ToName = spell(To).str();
    P.T.ToOffset = begin(To);
    unsigned Semi = To + 1;
    if (!punct(Semi, ';'))
      return missingSemi(To, End, "the transition");
    if (Bad)
      return Semi + 1;

    std::unique_ptr<GuardNode> Guard;
    if (P.T.K == EventGraphTransition::Guarded) {
      // Out of an instant unit, no time passes: nothing crosses, and the
      // guard is tested as written (strict '<', '==' and all).
      bool FromInstant = false;
      for (const EventGraphUnit &U : G.Units)
        if (U.Name == P.FromName && U.Offset < P.FromOffset)
          FromInstant = U.Kind == BehaviorKind::Instant;
      unsigned Errors = Diags.errorCount();
      Guard = parseGuard(GuardB, GuardE);
      if (!FromInstant)
        checkEquality(*Guard, /*Whole=*/true);
      if (Diags.errorCount() != Errors)
        return Semi + 1;
      P.T.Discrete = FromInstant || !Guard->HasComparison;
    }

    std::string FromUnit = unitRef(P.FromName);
    std::string ToUnit =
        P.ToName == "stop" ? "::oce::EventGraph::stop()" : unitRef(P.ToName);
    unsigned From = begin(Q);
    switch (P.T.K) {
    case EventGraphTransition::Always:
      replace(From, end(Semi) - From,
              "::oce::EventGraph::transition(" + FromUnit + ", " + ToUnit +
                  ");");
      break;
    case EventGraphTransition::Zeno:
      replace(From, end(Semi) - From,
              "::oce::EventGraph::onZeno(" + FromUnit + ", " + ToUnit + ");");
      break;
    case EventGraphTransition::Guarded: {
      std::string Head = "::oce::EventGraph::transition(" + FromUnit + ", ";
      std::string Tail;
      const GuardNode *Root = Guard.get();
      while (Root->K == GuardNode::Paren && Root->HasComparison)
        Root = Root->L.get();
      if (P.T.Discrete) {
        Head += "::oce::Condition::discrete(::oce::lowered<bool>([&](const "
                "::oce::Clock &oce_clock) -> bool { ";
        Head += TimeDeclarations;
        Head += "return static_cast<bool>(";
        Tail = ");";
      } else {
        Head += Root->K == GuardNode::Compare && Root->Cmp == GuardNode::Equal
                    ? "::oce::Condition::either("
                    : "::oce::Condition::rising(";
        Head += "::oce::lowered<double>([&](const ::oce::Clock &oce_clock) "
                "-> double { ";
        Head += TimeDeclarations;
        Head += "return ";
        Tail = ";";
      }
      Tail += " }), \"" + cString(P.T.Guard) + "\"), " + ToUnit + ");";
      replace(From, end(GuardB - 1) - From, Head);
      if (P.T.Discrete)
        recordComparisons(*Guard, P.T.Guard);
      else
        lowerGuard(*Guard, P.T.Guard);
      replace(begin(GuardE), end(Semi) - begin(GuardE), Tail);
      break;
    }
    case EventGraphTransition::Start:
      break;
    }
    Pending.push_back(std::move(P));
    return Semi + 1;
  }

  /// Looks up the names of the transitions, in the order written.
  void resolve(EventGraphDecl &G, std::vector<PendingTransition> &Pending) {
    auto Find = [&](const std::string &Name, unsigned At) -> int {
      for (size_t I = 0; I < G.Units.size(); ++I) {
        if (G.Units[I].Name != Name)
          continue;
        if (G.Units[I].Offset > At) {
          report(DiagID::err_eg_used_before_declared, At, {Name});
          report(DiagID::note_eg_declared, G.Units[I].Offset, {Name});
          return EventGraphTransition::UnknownUnit;
        }
        return static_cast<int>(I);
      }
      std::string Hint;
      unsigned Best = ~0u;
      for (const EventGraphUnit &U : G.Units) {
        unsigned D = llvm::StringRef(U.Name).edit_distance(Name, true, 3);
        if (D < Best && D <= std::max<size_t>(1, Name.size() / 3)) {
          Best = D;
          Hint = "; did you mean '" + U.Name + "'?";
        }
      }
      report(DiagID::err_eg_unknown_behavior, At, {Name, G.Name, Hint});
      return EventGraphTransition::UnknownUnit;
    };
    for (PendingTransition &P : Pending) {
      if (P.T.K != EventGraphTransition::Start)
        P.T.From = Find(P.FromName, P.FromOffset);
      P.T.To = P.ToName == "stop" ? EventGraphTransition::StopUnit
                                  : Find(P.ToName, P.T.ToOffset);
      G.Transitions.push_back(P.T);
    }
  }

  //===--- Guards ------------------------------------------------------===//

  /// The operator at \p P of a comparison, and its length in tokens (0 if
  /// there is none): < <= > >= == != (and not_eq).
  unsigned comparisonAt(unsigned P, GuardNode::Side &Side,
                        bool &NotEqual) const {
    NotEqual = false;
    if (word(P, "not_eq")) {
      NotEqual = true;
      return 1;
    }
    if (tok(P).Kind != TokenKind::Punctuator)
      return 0;
    char C = Text[tok(P).Begin];
    auto Next = [&](char N) { return joined(P) && punct(P + 1, N); };
    auto Prev = [&](char N) {
      return P > 0 && joined(P - 1) && punct(P - 1, N);
    };
    switch (C) {
    case '<':
      if (Prev('<') || Next('<'))
        return 0; // <<, <<=
      if (Next('=')) {
        if (joined(P + 1) && punct(P + 2, '>'))
          return 0; // <=>
        Side = GuardNode::Less;
        return 2;
      }
      Side = GuardNode::Less;
      return 1;
    case '>':
      if (Prev('-') || Prev('>') || Next('>') || Prev('='))
        return 0; // ->, >>, >>=, the end of <=>
      Side = GuardNode::Greater;
      return Next('=') ? 2 : 1;
    case '=':
      if (!Next('='))
        return 0;
      if (Prev('=') || Prev('!') || Prev('<') || Prev('>'))
        return 0;
      Side = GuardNode::Equal;
      return 2;
    case '!':
      if (!Next('='))
        return 0;
      NotEqual = true;
      return 2;
    default:
      return 0;
    }
  }

  /// For a '<' after a name: the position of the '>' that closes it as a
  /// template argument list (static_cast<double>(n), numeric_limits<int>::),
  /// or None when it is a comparison.
  unsigned templateClose(unsigned P, unsigned E) const {
    if (P == 0 || !isWord(P - 1))
      return None;
    int Depth = 1;
    for (unsigned Q = P + 1; Q < E;) {
      if (isOpener(Q)) {
        Q = skip(Q, E);
        continue;
      }
      if (punct(Q, '<')) {
        ++Depth;
      } else if (punct(Q, '>') &&
                 !(Q > 0 && joined(Q - 1) && punct(Q - 1, '-'))) {
        if (--Depth == 0) {
          bool Follows = Q + 1 < E && (punct(Q + 1, '(') || punct(Q + 1, '{') ||
                                       punct2(Q + 1, ':', ':'));
          return Follows ? Q : None;
        }
      } else if (!isWord(Q) && tok(Q).Kind != TokenKind::Number &&
                 !punct(Q, ',') && !punct(Q, ':') && !punct(Q, '*') &&
                 !punct(Q, '&')) {
        return None;
      }
      ++Q;
    }
    return None;
  }

  /// True for a range with a '?:', a ',' or an assignment at its top: one
  /// test as a whole.
  bool opaque(unsigned B, unsigned E) const {
    for (unsigned Q = B; Q < E;) {
      if (isOpener(Q)) {
        Q = skip(Q, E);
        continue;
      }
      if (punct(Q, '?') || punct(Q, ',') || isAssign(Q))
        return true;
      ++Q;
    }
    return false;
  }

  /// The last top-level '||' (Or) or '&&' (And) in [B, E): position and
  /// length, or None.
  std::pair<unsigned, unsigned> lastLogical(unsigned B, unsigned E,
                                            bool Or) const {
    std::pair<unsigned, unsigned> Found{None, 0};
    char C = Or ? '|' : '&';
    for (unsigned Q = B; Q < E;) {
      if (isOpener(Q)) {
        Q = skip(Q, E);
        continue;
      }
      if (word(Q, Or ? "or" : "and")) {
        Found = {Q, 1};
      } else if (punct2(Q, C, C) && !(joined(Q + 1) && punct(Q + 2, '='))) {
        Found = {Q, 2};
        ++Q;
      }
      ++Q;
    }
    return Found;
  }

  std::unique_ptr<GuardNode> leaf(unsigned B, unsigned E) const {
    auto N = std::make_unique<GuardNode>();
    N->K = GuardNode::Flag;
    N->B = B;
    N->E = E;
    return N;
  }

  /// C++'s precedence: || below &&, below the comparisons; '!' and
  /// parentheses around a part that compares.
  std::unique_ptr<GuardNode> parseGuard(unsigned B, unsigned E) {
    if (B >= E || opaque(B, E))
      return leaf(B, E);
    for (bool Or : {true, false}) {
      auto [Op, Len] = lastLogical(B, E, Or);
      if (Op == None || Op == B || Op + Len >= E)
        continue;
      auto N = std::make_unique<GuardNode>();
      N->K = Or ? GuardNode::Or : GuardNode::And;
      N->B = B;
      N->E = E;
      N->Op = Op;
      N->OpLen = Len;
      N->L = parseGuard(B, Op);
      N->R = parseGuard(Op + Len, E);
      N->HasComparison = N->L->HasComparison || N->R->HasComparison;
      return N;
    }
    // Comparisons at the top of [B, E).
    unsigned Op = None, OpLen = 0, Count = 0;
    GuardNode::Side Side = GuardNode::Less;
    bool NotEqual = false;
    for (unsigned Q = B; Q < E;) {
      if (isOpener(Q)) {
        Q = skip(Q, E);
        continue;
      }
      if (punct(Q, '<')) {
        unsigned Close = templateClose(Q, E);
        if (Close != None) {
          Q = Close + 1;
          continue;
        }
      }
      GuardNode::Side S = GuardNode::Less;
      bool NE = false;
      unsigned Len = comparisonAt(Q, S, NE);
      if (Len) {
        if (++Count == 2) {
          report(DiagID::err_eg_two_comparisons, begin(Q), {normalized(B, E)});
          return leaf(B, E);
        }
        Op = Q;
        OpLen = Len;
        Side = S;
        NotEqual = NE;
        Q += Len;
        continue;
      }
      ++Q;
    }
    if (Count == 1) {
      if (NotEqual || Op == B || Op + OpLen >= E)
        return leaf(B, E); // '!=' is a test; a missing side is Clang's
      auto N = leaf(B, E);
      N->K = GuardNode::Compare;
      N->Cmp = Side;
      N->Op = Op;
      N->OpLen = OpLen;
      N->HasComparison = true;
      return N;
    }
    // !( ... ) and ( ... ) around a part that compares.
    if ((punct(B, '!') && !(joined(B) && punct(B + 1, '='))) ||
        word(B, "not")) {
      auto Inner = parseGuard(B + 1, E);
      if (!Inner->HasComparison ||
          (Inner->K != GuardNode::Paren && Inner->K != GuardNode::Not))
        return leaf(B, E);
      auto N = leaf(B, E);
      N->K = GuardNode::Not;
      N->Op = B;
      N->OpLen = 1;
      N->HasComparison = true;
      N->L = std::move(Inner);
      return N;
    }
    if (punct(B, '(')) {
      Closing C = close(B, E);
      if (C.Ok && C.At == E - 1) {
        auto Inner = parseGuard(B + 1, E - 1);
        auto N = leaf(B, E);
        N->K = GuardNode::Paren;
        N->HasComparison = Inner->HasComparison;
        N->L = std::move(Inner);
        return N;
      }
    }
    return leaf(B, E);
  }

  /// '==' is a crossing in either direction, which min and max cannot
  /// combine: only the whole guard may be one.
  void checkEquality(const GuardNode &N, bool Whole) {
    if (N.K == GuardNode::Compare && N.Cmp == GuardNode::Equal && !Whole)
      report(DiagID::err_eg_equality_inside, begin(N.Op), {});
    bool Keep = Whole && N.K == GuardNode::Paren;
    if (N.L)
      checkEquality(*N.L, Keep);
    if (N.R)
      checkEquality(*N.R, false);
  }

  /// The comparisons of a guard tested as written, for the dimension
  /// check's messages.
  void recordComparisons(const GuardNode &N, const std::string &Guard) {
    if (N.K == GuardNode::Compare)
      Comparisons.push_back({begin(N.Op), Guard});
    if (N.L)
      recordComparisons(*N.L, Guard);
    if (N.R)
      recordComparisons(*N.R, Guard);
  }

  /// The truth function of \p N: positive when it holds.
  void lowerGuard(const GuardNode &N, const std::string &Guard) {
    if (!N.HasComparison) {
      insert(begin(N.B), "::oce::guard_flag(");
      insert(end(N.E - 1), ")");
      return;
    }
    switch (N.K) {
    case GuardNode::Or:
    case GuardNode::And:
      insert(begin(N.B),
             N.K == GuardNode::Or ? "::oce::guard_or(" : "::oce::guard_and(");
      lowerGuard(*N.L, Guard);
      replace(begin(N.Op), end(N.Op + N.OpLen - 1) - begin(N.Op), ",");
      lowerGuard(*N.R, Guard);
      insert(end(N.E - 1), ")");
      return;
    case GuardNode::Not:
      replace(begin(N.Op), end(N.Op) - begin(N.Op), "-(");
      lowerGuard(*N.L, Guard);
      insert(end(N.E - 1), ")");
      return;
    case GuardNode::Paren:
      lowerGuard(*N.L, Guard);
      return;
    case GuardNode::Compare: {
      // a >= b: a - b; a <= b: -(a - b), which is b - a, with the two
      // sides where they were written (and their columns).
      unsigned OpB = begin(N.Op), OpE = end(N.Op + N.OpLen - 1);
      insert(begin(N.B), N.Cmp == GuardNode::Less ? "-::oce::guard_value(("
                                                  : "::oce::guard_value((");
      insert(end(N.Op - 1), ")");
      replace(OpB, OpE - OpB, "-");
      insert(begin(N.Op + N.OpLen), "(");
      insert(end(N.E - 1), "))");
      Comparisons.push_back({OpB, Guard});
      return;
    }
    case GuardNode::Flag:
      return;
    }
  }

  std::vector<EventGraphDecl> &Graphs;
  std::vector<GuardComparison> &Comparisons;
  bool Chunked = false; ///< the graph being lowered is lowered in chunks
};

} // namespace

void EventGraphLowering::lower(const SourceFile &File,
                               llvm::ArrayRef<Token> Tokens, Rewriter &Edits,
                               DiagnosticSink &Diags) {
  Lowerer(File, Tokens, Edits, Diags, Graphs, Comparisons).run();
}

void EventGraphLowering::finish(PrepassResult &Result) {
  Result.EventGraphs = std::move(Graphs);
  Result.GuardComparisons = std::move(Comparisons);
}

} // namespace ocepp

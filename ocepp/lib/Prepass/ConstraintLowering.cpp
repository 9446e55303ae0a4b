//===- ConstraintLowering.cpp - 'constraint' and 'constraints' ------------===//
//
// Both constructs are read from the significant tokens and lowered by edits
// around the text the user wrote: parameters, deviation and time-constant
// expressions, and the operands of statements stay where they were, so
// Clang's and the dimension check's messages point at their own line and
// column. Only the words of the constructs are replaced.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Prepass/ConstraintLowering.h"
#include "ocepp/Basic/Diagnostics.h"
#include "ocepp/Basic/SourceFile.h"
#include "ocepp/Prepass/SignificantTokens.h"

#include "llvm/ADT/StringSwitch.h"

namespace ocepp {

namespace {

constexpr unsigned None = ~0u;

/// Names a constraint's parameter cannot take: its members would hide
/// ::oce::ID_Constraint's, or the deviation's own parameters.
bool isConstraintMember(llvm::StringRef W) {
  return llvm::StringSwitch<bool>(W)
      .Cases("deviation", "evaluate", "name", "rows", "points", "tau", true)
      .Cases("setTau", "values", "call", "rowsOf", "oce_setup", true)
      .Default(false);
}

struct Parameter {
  std::string Name;
  unsigned NameAt = 0;
  bool HasDefault = false;
  bool IsPoint = false;
};

class Lowerer : ConstructLowerer {
public:
  Lowerer(const SourceFile &File, llvm::ArrayRef<Token> Tokens, Rewriter &Edits,
          DiagnosticSink &Diags)
      : ConstructLowerer(File, Tokens, Edits, Diags) {}

  void run() {
    bool Declarations = !declaresWord("constraint");
    bool Blocks = !declaresWord("constraints");
    bool Lowered = false;
    for (unsigned P = 0; P < size(); ++P) {
      if (!startsDeclaration(P))
        continue;
      unsigned Last = P;
      if (Declarations && word(P, "constraint"))
        Last = lowerDeclaration(P);
      else if (Blocks && word(P, "constraints"))
        Last = lowerBlock(P);
      if (Last != P) {
        Lowered = true;
        P = Last;
      }
    }
    if (Lowered)
      includeFirst(ConstraintHeader);
  }

private:
  /// The body { ... } opened at \p LB, checked for balance and for
  /// directives between its items: true with \p RB at its '}'. False after
  /// reporting, with \p Resume where lowering goes on: the file's last token
  /// after unbalanced brackets (nothing after them can be read), the '}'
  /// after a directive.
  bool body(unsigned LB, const std::string &What, unsigned &RB,
            unsigned &Resume) {
    Closing BC = close(LB, size());
    if (!BC.Ok) {
      if (BC.At == size()) {
        report(DiagID::err_ct_unclosed, File.size(), {What});
        report(DiagID::note_eg_opened, begin(LB), {"{"});
      } else {
        unsigned At = BC.Opener == LB ? BC.At : BC.Opener;
        report(DiagID::err_ct_unbalanced, begin(At), {spell(At).str(), What});
      }
      Resume = size() - 1;
      return false;
    }
    RB = Resume = BC.At;
    for (unsigned Q = LB; Q < BC.At; ++Q)
      for (unsigned I = Sig[Q] + 1; I < Sig[Q + 1]; ++I)
        if (Tokens[I].InDirective) {
          report(DiagID::err_ct_directive, Tokens[I].Begin, {What});
          return false;
        }
    return true;
  }

  /// The next ';' at the top level of [Q, End), or End.
  unsigned semicolon(unsigned Q, unsigned End) const {
    while (Q < End && !punct(Q, ';'))
      Q = skip(Q, End);
    return Q;
  }

  /// The first bracket in [B, E) left open: its closer missing or past a
  /// '{', '}' or ';' (a clause's expression holds none); E if none is.
  unsigned openBracket(unsigned B, unsigned E) const {
    for (unsigned P = B; P < E; ++P) {
      if (!isOpener(P))
        continue;
      Closing C = close(P, E);
      if (!C.Ok || statementBreak(P + 1, C.At) != C.At)
        return P;
      P = C.At;
    }
    return E;
  }

  //===--- constraint Name(params) { deviation: ...; tau: ...; } --------===//

  unsigned lowerDeclaration(unsigned P) {
    unsigned NameP = P + 1, LP = P + 2;
    if (isWord(NameP) &&
        reportTruncatedHead(LP, "constraint '" + spell(NameP).str() + "'",
                            "its parameters"))
      return size() - 1;
    if (!isWord(NameP) || !punct(LP, '('))
      return P; // 'constraint = 1', 'constraint(x)': C++
    Closing PC = close(LP, size());
    if (leftOpen(LP, PC)) {
      // 'constraint A(B x {...}': A's '(' was left open (the ')' that
      // closes it, if any, is another construct's).
      report(
          DiagID::err_ct_unbalanced, begin(LP),
          {"(", "the parameters of constraint '" + spell(NameP).str() + "'"});
      return P;
    }
    if (!PC.Ok)
      return P;
    unsigned RP = PC.At, LB = RP + 1;
    if (!punct(LB, '{'))
      return P; // 'constraint make(int);': a declaration of C++
    // A body of C++ statements is a function returning a type
    // 'constraint'; a body left open is reported as the construct's.
    bool Clause = (isWord(LB + 1) && isSingleColon(LB + 2)) ||
                  punct(LB + 1, '}') || !close(LB, size()).Ok;
    if (!Clause)
      return P;
    std::string Name = spell(NameP).str();
    std::string What = "constraint '" + Name + "'";
    unsigned RB, Resume;
    if (!body(LB, What, RB, Resume))
      return Resume;
    unsigned ErrorsBefore = Diags.errorCount();

    std::vector<Parameter> Params;
    std::vector<unsigned> Commas;
    readParameters(Name, LP, RP, Params, Commas);
    std::vector<const Parameter *> Points;
    for (const Parameter &Par : Params)
      if (Par.IsPoint)
        Points.push_back(&Par);
    if (Points.empty() && Diags.errorCount() == ErrorsBefore)
      report(DiagID::err_ct_no_points, begin(NameP), {Name});

    // The clauses.
    unsigned Deviation = None, Tau = None;
    unsigned Q = LB + 1;
    while (Q < RB) {
      if (punct(Q, ';')) {
        ++Q;
        continue;
      }
      bool IsDeviation = word(Q, "deviation"), IsTau = word(Q, "tau");
      if ((!IsDeviation && !IsTau) || !isSingleColon(Q + 1)) {
        report(DiagID::err_ct_expected_clause, begin(Q), {Name});
        Q = semicolon(Q, RB) + 1;
        continue;
      }
      unsigned &Slot = IsDeviation ? Deviation : Tau;
      std::string Word = spell(Q).str();
      if (Slot != None) {
        report(DiagID::err_ct_second_clause, begin(Q), {Word, Name});
        report(DiagID::note_eg_first, begin(Slot), {});
      } else {
        Slot = Q;
      }
      unsigned Semi = semicolon(Q + 2, RB);
      if (unsigned Open = openBracket(Q + 2, Semi); Open != Semi) {
        // 'deviation: norm(a ...; tau: ...': a bracket left open, whose
        // closer is past the clause's end.
        report(DiagID::err_ct_unbalanced, begin(Open),
               {spell(Open).str(),
                "the '" + Word + ":' expression of constraint '" + Name + "'"});
        Q = RB;
        continue;
      }
      if (Semi == RB)
        report(DiagID::err_ct_missing_semi, end(RB - 1), {Word});
      else if (Semi == Q + 2)
        report(DiagID::err_ct_empty_clause, begin(Semi), {Word});
      Q = Semi + 1;
    }
    if (Deviation == None)
      report(DiagID::err_ct_no_deviation, begin(NameP), {Name});
    if (Diags.errorCount() != ErrorsBefore)
      return RB;

    std::string Base = "::oce::UserConstraint<" + Name + ", " +
                       std::to_string(Points.size()) + ">";
    replace(begin(P), end(LP) - begin(P),
            "class " + Name + " : public " + Base + " { ");
    for (unsigned C : Commas)
      replace(begin(C), 1, ";");
    replace(begin(RP), end(LB) - begin(RP),
            "; public: " + constructors(Name, Base, Params, Points));

    std::string Signature = "template <typename oce_T> auto deviation(";
    for (const Parameter *Pt : Points)
      Signature += "[[maybe_unused]] const ::oce::PointPosition<oce_T> &" +
                   Pt->Name + ", ";
    Signature += "[[maybe_unused]] const ::oce::ConstraintTime<oce_T> &t) "
                 "const { return ";
    replace(begin(Deviation), end(Deviation + 1) - begin(Deviation), Signature);
    replace(begin(semicolon(Deviation + 2, RB)), 1, "; }");
    if (Tau != None) {
      replace(begin(Tau), end(Tau + 1) - begin(Tau),
              "void oce_setup() { ::oce::constrain_within(*this, ");
      replace(begin(semicolon(Tau + 2, RB)), 1, "); }");
      replace(begin(RB), 1, "};");
    } else {
      replace(begin(RB), 1, "void oce_setup() {} };");
    }
    if (EditFailed)
      report(DiagID::err_ct_internal, begin(NameP), {What});
    EditFailed = false;
    return RB;
  }

  /// The type of parameter [B, NameAt) names ID_Point (oce::, ::oce::).
  bool namesPoint(unsigned B, unsigned NameAt) const {
    for (unsigned K = B; K < NameAt; ++K)
      if (word(K, "ID_Point"))
        return true;
    return false;
  }

  void readParameters(const std::string &Name, unsigned LP, unsigned RP,
                      std::vector<Parameter> &Params,
                      std::vector<unsigned> &Commas) {
    if (RP == LP + 1 || (RP == LP + 2 && word(LP + 1, "void")))
      return;
    bool SeenDefault = false;
    unsigned Index = 0;
    for (auto [B, E] : arguments(LP, RP)) {
      ++Index;
      if (E < RP)
        Commas.push_back(E);
      unsigned Eq = None;
      int Angles = 0;
      for (unsigned K = B; K < E; K = skip(K, E)) {
        if (punct(K, '<') && K > B && isWord(K - 1))
          ++Angles;
        else if (punct(K, '>') && Angles > 0)
          --Angles;
        else if (Angles == 0 && isAssign(K)) {
          Eq = K;
          break;
        }
      }
      unsigned NameEnd = Eq == None ? E : Eq;
      if (NameEnd < B + 2 || !isWord(NameEnd - 1)) {
        report(DiagID::err_ct_param_name, begin(B < E ? B : E),
               {std::to_string(Index), Name});
        continue;
      }
      Parameter Par;
      Par.NameAt = NameEnd - 1;
      Par.Name = spell(Par.NameAt).str();
      Par.HasDefault = Eq != None;
      Par.IsPoint = namesPoint(B, Par.NameAt);
      std::string Why;
      if (Par.Name == "t")
        Why = "the time 't' of the deviation";
      else if (isConstraintMember(Par.Name))
        Why = "'oce::ID_Constraint::" + Par.Name + "'";
      else if (llvm::StringRef(Par.Name).startswith("oce_"))
        Why = "the names ocepp gives its own (oce_...)";
      else if (Par.Name == Name)
        Why = "the constraint's own name";
      if (!Why.empty())
        report(DiagID::err_ct_param_reserved, begin(Par.NameAt),
               {Par.Name, Name, Why});
      if (Par.IsPoint) {
        bool Reference = false;
        for (unsigned K = B; K < Par.NameAt; ++K)
          Reference = Reference || punct(K, '&');
        if (!Reference)
          report(DiagID::err_ct_point_reference, begin(Par.NameAt),
                 {Par.Name, Name});
        if (Par.HasDefault)
          report(DiagID::err_ct_point_default, begin(Eq), {Par.Name, Name});
      } else if (SeenDefault && !Par.HasDefault) {
        report(DiagID::err_ct_param_default, begin(Par.NameAt),
               {Par.Name, Name});
      }
      SeenDefault = SeenDefault || Par.HasDefault;
      Params.push_back(Par);
    }
  }

  /// One constructor per number of arguments the defaults allow; a
  /// parameter left out keeps its member's initializer.
  static std::string
  constructors(const std::string &Name, const std::string &Base,
               const std::vector<Parameter> &Params,
               const std::vector<const Parameter *> &Points) {
    size_t First = Params.size();
    for (size_t I = 0; I < Params.size(); ++I)
      if (Params[I].HasDefault) {
        First = I;
        break;
      }
    std::string S;
    for (size_t Arity = First; Arity <= Params.size(); ++Arity) {
      S += "explicit " + Name + "(";
      for (size_t I = 0; I < Arity; ++I)
        S += (I ? ", decltype(" : "decltype(") + Params[I].Name + ") oce_p_" +
             Params[I].Name;
      S += ") : " + Base + "(\"" + Name + "\", {";
      for (size_t I = 0; I < Points.size(); ++I)
        S += (I ? ", &oce_p_" : "&oce_p_") + Points[I]->Name;
      S += "})";
      for (size_t I = 0; I < Arity; ++I)
        S += ", " + Params[I].Name + "(static_cast<decltype(" + Params[I].Name +
             ") &&>(oce_p_" + Params[I].Name + "))";
      S += " { oce_setup(); } ";
    }
    return S;
  }

  //===--- constraints (system) { statements } --------------------------===//

  unsigned lowerBlock(unsigned P) {
    unsigned LP = P + 1;
    if (LP < size() &&
        reportTruncatedHead(LP, "a constraints block", "the system"))
      return size() - 1;
    if (!punct(LP, '('))
      return P;
    Closing PC = close(LP, size());
    if (leftOpen(LP, PC)) {
      // 'constraints (s { ... }': the system's '(' was left open.
      report(DiagID::err_ct_unbalanced, begin(LP),
             {"(", "the system of a constraints block"});
      return P;
    }
    if (!PC.Ok || !punct(PC.At + 1, '{'))
      return P; // 'constraints(x);': a call
    unsigned RP = PC.At, LB = RP + 1;
    std::string What = "the constraints block";
    unsigned RB, Resume;
    if (!body(LB, What, RB, Resume))
      return Resume;
    unsigned ErrorsBefore = Diags.errorCount();
    if (tok(P).BraceDepth == 0)
      report(DiagID::err_cs_outside_function, begin(P), {});
    if (RP == LP + 1)
      report(DiagID::err_cs_empty_system, begin(RP), {});
    if (Diags.errorCount() != ErrorsBefore)
      return RB;

    replace(begin(P), end(LP) - begin(P),
            "{ ::oce::InverseDynamics &oce_system = ::oce::constraint_system(");
    replace(begin(RP), end(LB) - begin(RP), "); ");
    unsigned Q = LB + 1;
    while (Q < RB) {
      if (punct(Q, ';')) {
        ++Q;
        continue;
      }
      unsigned Semi = semicolon(Q, RB);
      if (Semi == RB) {
        report(DiagID::err_cs_missing_semi, end(RB - 1), {});
        break;
      }
      lowerStatement(Q, Semi);
      Q = Semi + 1;
    }
    if (EditFailed && Diags.errorCount() == ErrorsBefore)
      report(DiagID::err_ct_internal, begin(P), {What});
    EditFailed = false;
    return RB;
  }

  /// '==' on its own at \p K (not '<=', '>=', '!=', '===').
  bool isEquality(unsigned K) const {
    if (!punct2(K, '=', '='))
      return false;
    if (joined(K + 1) && punct(K + 2, '='))
      return false;
    return !(K > 0 && joined(K - 1) &&
             tok(K - 1).Kind == TokenKind::Punctuator &&
             llvm::StringRef("<>!=").contains(Text[tok(K - 1).Begin]));
  }

  void lowerStatement(unsigned B, unsigned Semi) {
    // The top-level '==', 'on' and 'within' of [B, Semi).
    unsigned Eq = None, On = None, Within = None;
    for (unsigned K = B; K < Semi; K = skip(K, Semi)) {
      if (Eq == None && On == None && isEquality(K))
        Eq = K;
      else if (Eq == None && On == None && K > B && word(K, "on"))
        On = K;
      else if (Within == None && K > B && word(K, "within"))
        Within = K;
      else if (isAssign(K)) {
        report(DiagID::err_cs_assignment, begin(K), {});
        return;
      }
    }
    unsigned End = Within == None ? Semi : Within;
    if (Within != None && Within + 1 == Semi) {
      report(DiagID::err_cs_empty_within, end(Within), {});
      return;
    }
    std::string Call;
    if (Eq != None || On != None) {
      unsigned Op = Eq != None ? Eq : On;
      unsigned OpEnd = Eq != None ? Eq + 2 : On + 1;
      std::string OpText = Eq != None ? "==" : "on";
      if (Op == B) {
        report(
            DiagID::err_cs_missing_operand, begin(Op),
            {Eq != None ? "a point or a nail" : "a point", "before", OpText});
        return;
      }
      if (OpEnd >= End) {
        report(DiagID::err_cs_missing_operand, end(OpEnd - 1),
               {Eq != None ? "a point or a nail" : "a path", "after", OpText});
        return;
      }
      insert(begin(B),
             std::string(Within != None ? "::oce::constrain_within(" : "") +
                 (Eq != None ? "::oce::constrain_equal(oce_system, "
                             : "::oce::constrain_on(oce_system, "));
      replace(begin(Op), end(OpEnd - 1) - begin(Op), ",");
      insert(end(End - 1), ")");
    } else {
      // Name(args) or a qualified / template name: the last group is the
      // arguments.
      unsigned Open = None;
      for (unsigned K = B; K < End; K = skip(K, End))
        if (punct(K, '('))
          Open = K;
      bool NameOk = Open != None && Open > B && skip(Open, End) == End;
      for (unsigned K = B; NameOk && K < Open; ++K)
        NameOk = isWord(K) || punct(K, ':') || punct(K, '<') || punct(K, '>') ||
                 punct(K, ',') || tok(K).Kind == TokenKind::Number;
      if (!NameOk || (!isWord(B) && !punct(B, ':'))) {
        report(DiagID::err_cs_expected_statement, begin(B), {});
        return;
      }
      std::string Type = normalized(B, Open);
      bool NoArgs = punct(Open + 1, ')');
      replace(begin(B), end(Open) - begin(B),
              std::string(Within != None ? "::oce::constrain_within(" : "") +
                  "::oce::constrain_with<" + Type + ">(oce_system" +
                  (NoArgs ? "" : ", "));
    }
    if (Within != None) {
      replace(begin(Within), end(Within) - begin(Within), ",");
      insert(begin(Semi), ")");
    }
  }
};

} // namespace

void ConstraintLowering::lower(const SourceFile &File,
                               llvm::ArrayRef<Token> Tokens, Rewriter &Edits,
                               DiagnosticSink &Diags) {
  Lowerer(File, Tokens, Edits, Diags).run();
}

} // namespace ocepp

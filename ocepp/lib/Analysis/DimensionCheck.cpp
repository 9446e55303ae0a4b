//===- DimensionCheck.cpp - Stage 3: dimensional integrity ----------------===//
//
// Every expression gets a DimInfo, computed once from its operands:
//
//   Unknown   no declared dimension (plain double, a raw member): passes;
//   Literal   a numeric literal: a pure number in * and /, unknown in sums;
//   Known     a dimension, with the class that declares it when its type does;
//   Poisoned  an error was reported inside it: no further errors (no
//             cascades).
//
// Checks happen where dimensions meet: + - % and comparisons (equal),
// conversions and constructions into a dimensioned type (equal), every
// initialization (variables, members' defaults, constructors' initializers,
// the elements of braces), assignments and compound assignments, '?:'
// branches, returns, call arguments (direct, through pointers, to
// operators), math functions.
//
//===----------------------------------------------------------------------===//

#include "ocepp/Analysis/DimensionCheck.h"
#include "ocepp/Dimension/Dimension.h"
#include "ocepp/Prepass/DimensionLowering.h"
#include "ocepp/Prepass/Prepass.h"

#include "clang/AST/ASTContext.h"
#include "clang/AST/DeclCXX.h"
#include "clang/AST/DeclTemplate.h"
#include "clang/AST/ExprCXX.h"
#include "clang/AST/RecursiveASTVisitor.h"
#include "clang/Basic/SourceManager.h"
#include "clang/Lex/Lexer.h"
#include "llvm/ADT/DenseMap.h"
#include "llvm/ADT/DenseSet.h"
#include "llvm/ADT/StringSwitch.h"

#include <cassert>
#include <cmath>
#include <optional>
#include <vector>

using namespace clang;

namespace ocepp {

namespace {

/// A declared dimension: the value, the class whose type says so, and the
/// member alias the pre-pass wrote for its 'dimension:' declaration.
struct Declared {
  Dimension D;
  const CXXRecordDecl *Record = nullptr;
  const TypeAliasDecl *Alias = nullptr;
};

struct DimInfo {
  enum Kind { Unknown, Literal, Known, Poisoned } K = Unknown;
  Dimension D;
  const CXXRecordDecl *Record = nullptr; ///< when the type declares D
  const TypeAliasDecl *Alias = nullptr;

  static DimInfo known(Dimension D) {
    DimInfo I;
    I.K = Known;
    I.D = D;
    return I;
  }
  static DimInfo poisoned() {
    DimInfo I;
    I.K = Poisoned;
    return I;
  }
  static DimInfo literal() {
    DimInfo I;
    I.K = Literal;
    return I;
  }
  bool isKnown() const { return K == Known; }
  /// Known, or a literal (a pure number) where numbers scale.
  bool isNumber() const { return K == Known || K == Literal; }
};

/// How a math function treats dimensions.
enum class MathRule {
  None,
  Root2,         ///< sqrt: powers halve
  Root3,         ///< cbrt: powers third
  Power,         ///< pow(x, constant): powers multiply
  Keep,          ///< abs, fabs: the argument's
  Equal,         ///< min, max, hypot, fmod, ...: equal arguments, kept
  Atan2,         ///< equal arguments, dimensionless result
  Dimensionless, ///< exp, log, sin, ...: dimensionless argument and result
  Product,       ///< dot, cross: like a * b
  Direction,     ///< unit_vector: any argument, dimensionless result
};

MathRule mathRule(const FunctionDecl *FD) {
  const IdentifierInfo *II = FD->getIdentifier();
  if (!II)
    return MathRule::None;
  return llvm::StringSwitch<MathRule>(II->getName())
      .Cases("sqrt", "sqrtf", "sqrtl", MathRule::Root2)
      .Cases("cbrt", "cbrtf", "cbrtl", MathRule::Root3)
      .Cases("pow", "powf", "powl", MathRule::Power)
      .Cases("abs", "fabs", "fabsf", "fabsl", "labs", "llabs", MathRule::Keep)
      .Cases("min", "max", "fmin", "fmax", "hypot", MathRule::Equal)
      .Cases("fmod", "remainder", "fdim", "copysign", MathRule::Equal)
      .Cases("atan2", "atan2f", "atan2l", MathRule::Atan2)
      .Cases("exp", "exp2", "expm1", "log", "log10", MathRule::Dimensionless)
      .Cases("log2", "log1p", "sin", "cos", "tan", MathRule::Dimensionless)
      .Cases("asin", "acos", "atan", "sinh", "cosh", MathRule::Dimensionless)
      .Cases("tanh", "asinh", "acosh", "atanh", MathRule::Dimensionless)
      // The vector functions of the runtime's Vector3 (thesis §7.2.2).
      .Cases("dot", "cross", MathRule::Product)
      .Cases("magnitude", "norm", MathRule::Keep)
      .Case("unit_vector", MathRule::Direction)
      .Default(MathRule::None);
}

class Checker : public RecursiveASTVisitor<Checker> {
public:
  Checker(AnalysisContext &Ctx, bool Strict)
      : Ctx(Ctx), AST(Ctx.ast()), SM(AST.getSourceManager()), Strict(Strict),
        AliasName(&AST.Idents.get(DimensionAliasName)) {}

  bool shouldVisitTemplateInstantiations() const { return true; }
  bool shouldVisitImplicitCode() const { return false; }

  bool TraverseDecl(Decl *D) {
    // Nothing to check in system headers; instantiations they hold for our
    // types are reached from our code's own expressions.
    if (D && !isa<TranslationUnitDecl>(D) && D->getLocation().isValid() &&
        SM.isInSystemHeader(D->getLocation()))
      return true;
    auto *FD = dyn_cast_or_null<FunctionDecl>(D);
    if (FD)
      Functions.push_back(FD);
    bool R = RecursiveASTVisitor::TraverseDecl(D);
    if (FD)
      Functions.pop_back();
    return R;
  }

  bool TraverseLambdaExpr(LambdaExpr *L) {
    Functions.push_back(L->getCallOperator());
    bool R = RecursiveASTVisitor::TraverseLambdaExpr(L);
    Functions.pop_back();
    // A generic lambda's body above is its pattern; each call instantiates
    // it for the argument types, as a function template.
    if (FunctionTemplateDecl *FT = L->getDependentCallOperator())
      for (FunctionDecl *Spec : FT->specializations())
        if (R && Spec->hasBody())
          R = TraverseDecl(Spec);
    return R;
  }

  bool VisitExpr(Expr *E) {
    eval(E);
    return true;
  }

  // Declarations and statements are visited before the expressions in
  // them, so a mismatch is reported in the words of where it happens
  // (initialize, return, pass, assign) before the conversion inside it is
  // looked at.

  bool VisitVarDecl(VarDecl *VD) {
    const Expr *Init = VD->getInit();
    if (!Init || VD->getType()->isDependentType() || Init->isTypeDependent())
      return true;
    if (std::optional<Declared> Target = declared(VD->getType())) {
      checkValue(Init, *Target, DiagID::err_dim_init, {});
      return true;
    }
    DimInfo I = eval(Init);
    if (I.isKnown() && VD->getType()->getContainedDeducedType())
      Inferred[VD] = I; // auto carries what it was initialized with
    return true;
  }

  bool VisitFieldDecl(FieldDecl *FD) {
    const Expr *Init = FD->getInClassInitializer();
    if (!Init || FD->getType()->isDependentType() || Init->isTypeDependent())
      return true;
    if (std::optional<Declared> Target = declared(FD->getType()))
      checkValue(Init, *Target, DiagID::err_dim_init, {});
    return true;
  }

  bool TraverseConstructorInitializer(CXXCtorInitializer *Init) {
    // A member or base initializer, as written: 'Holder() : t(gl) {}'.
    if (Init->isWritten() && Init->getInit() &&
        !Init->getInit()->isTypeDependent()) {
      QualType T;
      if (FieldDecl *FD = Init->getAnyMember())
        T = FD->getType();
      else if (const Type *Base = Init->getBaseClass())
        T = QualType(Base, 0);
      if (std::optional<Declared> Target = declared(T))
        checkValue(Init->getInit(), *Target, DiagID::err_dim_init, {});
    }
    return RecursiveASTVisitor::TraverseConstructorInitializer(Init);
  }

  bool VisitReturnStmt(ReturnStmt *RS) {
    const Expr *Value = RS->getRetValue();
    if (!Value || Functions.empty() || Value->isTypeDependent())
      return true;
    if (std::optional<Declared> Target =
            declared(Functions.back()->getReturnType()))
      checkValue(Value, *Target, DiagID::err_dim_return, {});
    return true;
  }

private:
  //===--------------------------------------------------------------------===//
  // Declared dimensions of types
  //===--------------------------------------------------------------------===//

  std::optional<Declared> declared(QualType T) {
    if (T.isNull())
      return std::nullopt;
    T = T.getNonReferenceType();
    if (T->isDependentType())
      return std::nullopt;
    const auto *RD = T->getAsCXXRecordDecl();
    if (!RD)
      return std::nullopt;
    return declared(RD);
  }

  std::optional<Declared> declared(const CXXRecordDecl *RD) {
    RD = RD->getDefinition();
    if (!RD)
      return std::nullopt;
    auto It = Records.find(RD);
    if (It != Records.end())
      return It->second;
    Records[RD] = std::nullopt; // a guard against cyclic bases
    std::optional<Declared> R = lookUp(RD);
    Records[RD] = R;
    return R;
  }

  /// The class's own declaration, or the one it inherits, as C++ name
  /// lookup of the alias from outside the class finds it (and
  /// oce::dimension_of): through public bases only, and none when two bases
  /// have different ones (an ambiguous name).
  std::optional<Declared> lookUp(const CXXRecordDecl *RD) {
    for (const NamedDecl *ND : RD->lookup(AliasName))
      if (const auto *TA = dyn_cast<TypeAliasDecl>(ND->getUnderlyingDecl()))
        if (std::optional<Dimension> D = decode(TA->getUnderlyingType()))
          return Declared{*D, RD, TA};
    std::optional<Declared> Found;
    for (const CXXBaseSpecifier &B : RD->bases()) {
      if (B.getAccessSpecifier() != AS_public)
        continue;
      std::optional<Declared> D = declared(B.getType());
      if (!D)
        continue;
      if (Found && Found->D != D->D)
        return std::nullopt;
      if (!Found) {
        Found = D;
        Found->Record = RD;
      }
    }
    return Found;
  }

  /// ::oce::Dimension<M, L, T, I, K, N, J> to a Dimension.
  static std::optional<Dimension> decode(QualType T) {
    const auto *Spec = dyn_cast_or_null<ClassTemplateSpecializationDecl>(
        T.getCanonicalType()->getAsRecordDecl());
    if (!Spec || Spec->getName() != DimensionTemplateName)
      return std::nullopt;
    const auto *NS = dyn_cast<NamespaceDecl>(Spec->getDeclContext());
    if (!NS || NS->getName() != "oce")
      return std::nullopt;
    const TemplateArgumentList &Args = Spec->getTemplateArgs();
    if (Args.size() != Dimension::NumBase)
      return std::nullopt;
    std::array<long, Dimension::NumBase> Powers{};
    for (unsigned I = 0; I < Args.size(); ++I) {
      if (Args[I].getKind() != TemplateArgument::Integral)
        return std::nullopt;
      Powers[I] = static_cast<long>(Args[I].getAsIntegral().getExtValue());
    }
    return Dimension::fromPowers(Powers);
  }

  DimInfo fromType(QualType T) {
    std::optional<Declared> D = declared(T);
    if (!D)
      return {};
    DimInfo I = DimInfo::known(D->D);
    I.Record = D->Record;
    I.Alias = D->Alias;
    return I;
  }

  //===--------------------------------------------------------------------===//
  // Dimensions of expressions
  //===--------------------------------------------------------------------===//

  DimInfo eval(const Expr *E) {
    if (!E)
      return {};
    auto It = Memo.find(E);
    if (It != Memo.end())
      return Results[It->second];
    DimInfo R =
        E->isTypeDependent() || E->isValueDependent() ? DimInfo() : compute(E);
    remember(E, R);
    return R;
  }

  /// Memo[E] = R, R interned: a translation unit's expressions share a
  /// handful of results (a sample's: 363 known among 397,000), and a DimInfo
  /// holds seven rational powers (144 bytes), so a map of DimInfos took
  /// 160 MB and a sixth of ocepp's run growing it.
  void remember(const Expr *E, const DimInfo &R) {
    unsigned Index;
    if (!R.Record && !R.Alias && R.D == Dimension()) {
      Index = R.K; // one of the four plain results seeded in Results
      assert(Results[Index].K == R.K && "Results seeded out of Kind order");
    } else {
      Index = Results.size();
      Results.push_back(R);
    }
    Memo[E] = Index;
  }

  DimInfo compute(const Expr *E) {
    if (isa<IntegerLiteral>(E) || isa<FloatingLiteral>(E))
      return DimInfo::literal();
    if (const auto *P = dyn_cast<ParenExpr>(E))
      return eval(P->getSubExpr());
    if (const auto *FE = dyn_cast<FullExpr>(E))
      return eval(FE->getSubExpr());
    if (const auto *M = dyn_cast<MaterializeTemporaryExpr>(E))
      return eval(M->getSubExpr());
    if (const auto *B = dyn_cast<CXXBindTemporaryExpr>(E))
      return eval(B->getSubExpr());
    if (const auto *D = dyn_cast<CXXDefaultArgExpr>(E))
      return eval(D->getExpr());
    if (const auto *D = dyn_cast<CXXDefaultInitExpr>(E))
      return eval(D->getExpr());
    if (const auto *O = dyn_cast<OpaqueValueExpr>(E))
      return O->getSourceExpr() ? eval(O->getSourceExpr())
                                : fromType(E->getType());
    if (const auto *C = dyn_cast<CastExpr>(E))
      return cast(C);
    if (const auto *DR = dyn_cast<DeclRefExpr>(E)) {
      DimInfo I = fromType(E->getType());
      if (I.K == DimInfo::Unknown) {
        auto It = Inferred.find(DR->getDecl());
        if (It != Inferred.end())
          return It->second;
      }
      return I;
    }
    if (const auto *U = dyn_cast<UnaryOperator>(E))
      return unary(U);
    if (const auto *B = dyn_cast<BinaryOperator>(E))
      return binary(B->getOpcode(), B->getLHS(), B->getRHS(),
                    B->getOperatorLoc(), E, /*Overloaded=*/false);
    if (const auto *Op = dyn_cast<CXXOperatorCallExpr>(E))
      return overloadedOperator(Op);
    if (const auto *C = dyn_cast<AbstractConditionalOperator>(E))
      return conditional(C);
    if (const auto *C = dyn_cast<CXXConstructExpr>(E))
      return construct(C);
    if (const auto *C = dyn_cast<CallExpr>(E))
      return call(C);
    if (const auto *IL = dyn_cast<InitListExpr>(E))
      return initList(IL);
    return fromType(E->getType());
  }

  /// Braces around the elements of an array, an aggregate or a
  /// std::initializer_list: each element initializes its own element or
  /// member; braces around one scalar carry its dimension.
  DimInfo initList(const InitListExpr *IL) {
    if (!IL->isSemanticForm())
      if (const InitListExpr *Sem = IL->getSemanticForm())
        return eval(Sem);
    QualType T = IL->getType();
    if (const ArrayType *AT = AST.getAsArrayType(T)) {
      if (std::optional<Declared> Target = declared(AT->getElementType()))
        for (const Expr *Init : IL->inits())
          if (!isa<ImplicitValueInitExpr>(Init))
            checkValue(Init, *Target, DiagID::err_dim_init, {});
      return {};
    }
    const auto *RD = T->getAsCXXRecordDecl();
    if (!RD) {
      if (IL->getNumInits() == 1)
        return eval(IL->getInit(0));
      return {};
    }
    std::vector<QualType> Elements;
    if (const FieldDecl *FD = IL->getInitializedFieldInUnion()) {
      Elements.push_back(FD->getType());
    } else {
      for (const CXXBaseSpecifier &B : RD->bases())
        Elements.push_back(B.getType());
      for (const FieldDecl *FD : RD->fields())
        if (!FD->isUnnamedBitfield())
          Elements.push_back(FD->getType());
    }
    for (unsigned I = 0; I < IL->getNumInits() && I < Elements.size(); ++I) {
      const Expr *Init = IL->getInit(I);
      if (isa<ImplicitValueInitExpr>(Init))
        continue;
      if (std::optional<Declared> Target = declared(Elements[I]))
        checkValue(Init, *Target, DiagID::err_dim_init, {});
    }
    return fromType(T);
  }

  DimInfo cast(const CastExpr *C) {
    DimInfo Sub = eval(C->getSubExpr());
    switch (C->getCastKind()) {
    case CK_IntegralToBoolean:
    case CK_FloatingToBoolean:
    case CK_PointerToBoolean:
    case CK_MemberPointerToBoolean:
      return {};
    default:
      break;
    }
    std::optional<Declared> Target = declared(C->getType());
    if (!Target)
      return Sub; // conversions to undimensioned types carry the dimension
    if (Sub.isKnown() && Sub.D != Target->D) {
      reportConvert(C->getSubExpr()->getExprLoc(), Sub, C->getSubExpr(),
                    *Target);
      return DimInfo::poisoned();
    }
    if (Sub.K == DimInfo::Poisoned)
      return Sub;
    return fromType(C->getType());
  }

  DimInfo unary(const UnaryOperator *U) {
    switch (U->getOpcode()) {
    case UO_Minus:
    case UO_Plus:
    case UO_PreInc:
    case UO_PreDec:
    case UO_PostInc:
    case UO_PostDec:
      return eval(U->getSubExpr());
    case UO_Deref:
      return fromType(U->getType());
    default:
      return {};
    }
  }

  DimInfo overloadedOperator(const CXXOperatorCallExpr *Op) {
    OverloadedOperatorKind K = Op->getOperator();
    unsigned N = Op->getNumArgs();
    if (K == OO_Call || K == OO_Subscript || N > 2) {
      // operator(), operator[] (any number of arguments): as for calls.
      checkArguments(Op);
      DimInfo R = fromType(Op->getType());
      if (R.K == DimInfo::Unknown && Op->getDirectCallee())
        return deducedReturn(Op->getDirectCallee()); // a lambda's 'auto'
      return R;
    }
    if (N == 1) {
      if (K == OO_Minus || K == OO_Plus || K == OO_PlusPlus ||
          K == OO_MinusMinus)
        return eval(Op->getArg(0));
      return fromType(Op->getType());
    }
    std::optional<BinaryOperatorKind> B;
    switch (K) {
    case OO_Plus:
      B = BO_Add;
      break;
    case OO_Minus:
      B = BO_Sub;
      break;
    case OO_Star:
      B = BO_Mul;
      break;
    case OO_Slash:
      B = BO_Div;
      break;
    case OO_Percent:
      B = BO_Rem;
      break;
    case OO_Caret: // the thesis's cross product
      B = BO_Xor;
      break;
    case OO_Pipe: // the thesis's outer product
      B = BO_Or;
      break;
    case OO_Less:
      B = BO_LT;
      break;
    case OO_Greater:
      B = BO_GT;
      break;
    case OO_LessEqual:
      B = BO_LE;
      break;
    case OO_GreaterEqual:
      B = BO_GE;
      break;
    case OO_EqualEqual:
      B = BO_EQ;
      break;
    case OO_ExclaimEqual:
      B = BO_NE;
      break;
    case OO_Spaceship:
      B = BO_Cmp;
      break;
    case OO_Equal:
      B = BO_Assign;
      break;
    case OO_PlusEqual:
      B = BO_AddAssign;
      break;
    case OO_MinusEqual:
      B = BO_SubAssign;
      break;
    case OO_StarEqual:
      B = BO_MulAssign;
      break;
    case OO_SlashEqual:
      B = BO_DivAssign;
      break;
    default:
      break;
    }
    if (!B) {
      checkArguments(Op); // '<<', '&&', '->*', ...: arguments as for calls
      return fromType(Op->getType());
    }
    return binary(*B, Op->getArg(0), Op->getArg(1), Op->getOperatorLoc(), Op,
                  /*Overloaded=*/true);
  }

  DimInfo binary(BinaryOperatorKind K, const Expr *L, const Expr *R,
                 SourceLocation Loc, const Expr *E, bool Overloaded) {
    if (K == BO_Assign) {
      DimInfo Target = eval(L);
      if (Target.isKnown()) {
        Declared T;
        T.D = Target.D;
        T.Record = Target.Record;
        T.Alias = Target.Alias;
        if (!checkValue(R, T, DiagID::err_dim_assign, {}))
          return DimInfo::poisoned();
      }
    }
    DimInfo A = eval(L), B = eval(R);
    if (A.K == DimInfo::Poisoned || B.K == DimInfo::Poisoned)
      return DimInfo::poisoned();
    switch (K) {
    case BO_Add:
    case BO_Sub:
    case BO_Rem:
    case BO_AddAssign:
    case BO_SubAssign:
    case BO_RemAssign:
    case BO_LT:
    case BO_GT:
    case BO_LE:
    case BO_GE:
    case BO_EQ:
    case BO_NE:
    case BO_Cmp: {
      const char *Verb = K == BO_Add || K == BO_AddAssign   ? "add"
                         : K == BO_Sub || K == BO_SubAssign ? "subtract"
                         : K == BO_Rem || K == BO_RemAssign
                             ? "take the remainder of"
                             : "compare";
      if (A.isKnown() && B.isKnown() && A.D != B.D) {
        // An eventgraph's guard 'a <= b', lowered to a - b or kept: say so.
        if (const GuardComparison *G =
                K == BO_Sub || BinaryOperator::isComparisonOp(K)
                    ? guardAt(Loc, /*Lowered=*/K == BO_Sub)
                    : nullptr)
          report(Loc, DiagID::err_dim_guard,
                 {describe(A, L), describe(B, R), shortGuard(G->Guard)});
        else
          report(Loc, DiagID::err_dim_mismatch,
                 {Verb, describe(A, L), describe(B, R)});
        noteDeclared(A);
        noteDeclared(B);
        return DimInfo::poisoned();
      }
      if (Strict && (A.isKnown() != B.isKnown())) {
        const DimInfo &Dim = A.isKnown() ? A : B;
        const Expr *Other = A.isKnown() ? R : L;
        // Zero is zero in every unit: 'l > 0' is dimensionally sound.
        if (!Dim.D.isDimensionless() && !isLiteralZero(Other)) {
          // A guard's sides are in parentheses the pre-pass wrote.
          std::vector<const Expr *> Wrappers;
          const Expr *Shown =
              K == BO_Sub && guardAt(Loc, true) ? peel(Other, Wrappers) : Other;
          report(Other->getExprLoc(), DiagID::err_dim_unknown_operand,
                 {"'" + text(Shown) + "'", describe(Dim, A.isKnown() ? L : R)});
          noteDeclared(Dim);
          return DimInfo::poisoned();
        }
      }
      if (BinaryOperator::isComparisonOp(K))
        return {};
      if (K == BO_AddAssign || K == BO_SubAssign || K == BO_RemAssign)
        return A.isKnown() ? A : fromType(E->getType());
      if (A.isKnown())
        return A;
      if (B.isKnown())
        return B;
      return A.K == DimInfo::Literal && B.K == DimInfo::Literal
                 ? DimInfo::literal()
                 : DimInfo();
    }
    case BO_Xor:
    case BO_Or:
      if (!Overloaded)
        return {}; // bitwise on integers
      [[fallthrough]];
    case BO_Mul:
    case BO_Div: {
      if (!A.isNumber() || !B.isNumber())
        return {};
      if (A.K == DimInfo::Literal && B.K == DimInfo::Literal)
        return DimInfo::literal();
      Dimension D = K == BO_Div ? A.D / B.D : A.D * B.D;
      return named(D, E);
    }
    case BO_Assign:
      return A.K == DimInfo::Unknown ? fromType(E->getType()) : A;
    case BO_MulAssign:
    case BO_DivAssign:
      if (A.isKnown() && B.isKnown() && !B.D.isDimensionless()) {
        Dimension D = K == BO_MulAssign ? A.D * B.D : A.D / B.D;
        if (D.isOutOfRange())
          return named(D, E);
        report(Loc, DiagID::err_dim_compound,
               {K == BO_MulAssign ? "multiply" : "divide", describe(A, L),
                describe(B, R), "[" + D.str() + "]"});
        noteDeclared(A);
        noteDeclared(B);
        return DimInfo::poisoned();
      }
      return A;
    case BO_Comma:
      return B;
    default:
      return {};
    }
  }

  /// \p E without the conversions that only carry its dimension: implicit
  /// casts, temporaries, one-argument (converting or copying) constructions
  /// and conversion functions. \p Wrappers receives what was peeled.
  const Expr *peel(const Expr *E, std::vector<const Expr *> &Wrappers) {
    while (E) {
      const Expr *Inner = nullptr;
      if (const auto *FE = dyn_cast<FullExpr>(E))
        Inner = FE->getSubExpr();
      else if (const auto *M = dyn_cast<MaterializeTemporaryExpr>(E))
        Inner = M->getSubExpr();
      else if (const auto *B = dyn_cast<CXXBindTemporaryExpr>(E))
        Inner = B->getSubExpr();
      else if (const auto *P = dyn_cast<ParenExpr>(E))
        Inner = P->getSubExpr();
      else if (const auto *IC = dyn_cast<ImplicitCastExpr>(E))
        Inner = IC->getSubExpr();
      else if (const auto *C = dyn_cast<CXXConstructExpr>(E)) {
        if (isConversion(C))
          Inner = C->getArg(0);
      } else if (const auto *MC = dyn_cast<CXXMemberCallExpr>(E)) {
        if (isa_and_nonnull<CXXConversionDecl>(MC->getMethodDecl()))
          Inner = MC->getImplicitObjectArgument();
      }
      if (!Inner)
        break;
      Wrappers.push_back(E);
      E = Inner;
    }
    return E;
  }

  /// Checks that \p Value, which meets a value of \p Target's dimension,
  /// has it; reports \p ID ("cannot initialize %1 with %0", with \p Extra
  /// as %2...) otherwise. Returns false on a mismatch.
  bool checkValue(const Expr *Value, const Declared &Target, DiagID ID,
                  llvm::ArrayRef<std::string> Extra) {
    std::vector<const Expr *> Wrappers;
    const Expr *Inner = peel(Value, Wrappers);
    DimInfo I = eval(Inner);
    if (!I.isKnown() || I.D == Target.D)
      return true;
    std::vector<std::string> Args = {describe(I, Inner),
                                     describeDeclared(Target)};
    Args.insert(Args.end(), Extra.begin(), Extra.end());
    report(Inner->getExprLoc(), ID, Args);
    noteDeclared(I);
    noteDeclared(Target);
    // The conversions around it say no more.
    for (const Expr *W : Wrappers)
      remember(W, DimInfo::poisoned());
    return false;
  }

  /// \p D as the result of \p E: named after E's type if it declares D.
  DimInfo named(const Dimension &D, const Expr *E) {
    if (D.isOutOfRange()) {
      report(E->getExprLoc(), DiagID::err_dim_power_range, {text(E)});
      return DimInfo::poisoned();
    }
    DimInfo T = fromType(E->getType());
    if (T.isKnown() && T.D == D)
      return T;
    return DimInfo::known(D);
  }

  DimInfo conditional(const AbstractConditionalOperator *C) {
    DimInfo A = eval(C->getTrueExpr()), B = eval(C->getFalseExpr());
    if (A.K == DimInfo::Poisoned || B.K == DimInfo::Poisoned)
      return DimInfo::poisoned();
    if (A.isKnown() && B.isKnown() && A.D != B.D) {
      report(C->getQuestionLoc(), DiagID::err_dim_branches,
             {describe(A, C->getTrueExpr()), describe(B, C->getFalseExpr())});
      noteDeclared(A);
      noteDeclared(B);
      return DimInfo::poisoned();
    }
    return A.isKnown() ? A : B.isKnown() ? B : fromType(C->getType());
  }

  /// One written argument (the others defaulted), to a copy or a
  /// conversion: a constructor whose parameter has no dimension of its own
  /// ('Length(Scalar)', 'Length(double)', a template's 'Length(Q)') or a
  /// copy or move. One that takes a dimensioned value ('Spring(Stiffness)',
  /// 'Frequency(Time period)') is a call.
  bool isConversion(const CXXConstructExpr *C) {
    if (C->getNumArgs() == 0 || isa<CXXDefaultArgExpr>(C->getArg(0)))
      return false;
    for (unsigned I = 1; I < C->getNumArgs(); ++I)
      if (!isa<CXXDefaultArgExpr>(C->getArg(I)))
        return false;
    const CXXConstructorDecl *Ctor = C->getConstructor();
    if (!Ctor || Ctor->getNumParams() == 0 || Ctor->isCopyOrMoveConstructor())
      return true;
    // 'template <class Q> Length(Q)' takes the argument's own type.
    if (const FunctionTemplateDecl *FT = Ctor->getPrimaryTemplate())
      if (FT->getTemplatedDecl()->getNumParams() > 0 &&
          FT->getTemplatedDecl()->getParamDecl(0)->getType()->isDependentType())
        return true;
    return !declared(Ctor->getParamDecl(0)->getType());
  }

  DimInfo construct(const CXXConstructExpr *C) {
    std::optional<Declared> Target = declared(C->getType());
    if (isConversion(C)) {
      // A conversion or copy: the value keeps its dimension, or must match.
      const Expr *Arg = C->getArg(0);
      DimInfo I = eval(Arg);
      if (!Target)
        return I;
      if (I.isKnown() && I.D != Target->D) {
        reportConvert(Arg->getExprLoc(), I, Arg, *Target);
        return DimInfo::poisoned();
      }
      if (I.K == DimInfo::Poisoned)
        return I;
      return fromType(C->getType());
    }
    checkArguments(C);
    return fromType(C->getType());
  }

  DimInfo call(const CallExpr *C) {
    const FunctionDecl *FD = C->getDirectCallee();
    if (FD && !isa<CXXMethodDecl>(FD)) {
      MathRule Rule = mathRule(FD);
      if (Rule != MathRule::None && C->getNumArgs() >= 1)
        return math(Rule, FD, C);
    }
    if (const auto *MC = dyn_cast<CXXMemberCallExpr>(C))
      if (isa_and_nonnull<CXXConversionDecl>(MC->getMethodDecl()))
        return conversionFunction(MC);
    checkArguments(C);
    DimInfo R = fromType(C->getType());
    if (R.K == DimInfo::Unknown && FD)
      return deducedReturn(FD);
    return R;
  }

  /// 'operator Scalar()', 'operator double()': the object's value, in
  /// another type, as for a constructor that converts.
  DimInfo conversionFunction(const CXXMemberCallExpr *MC) {
    const Expr *Object = MC->getImplicitObjectArgument();
    DimInfo I = eval(Object);
    std::optional<Declared> Target = declared(MC->getType());
    if (!Target)
      return I;
    if (I.isKnown() && I.D != Target->D) {
      reportConvert(Object->getExprLoc(), I, Object, *Target);
      return DimInfo::poisoned();
    }
    if (I.K == DimInfo::Poisoned)
      return I;
    return fromType(MC->getType());
  }

  DimInfo math(MathRule Rule, const FunctionDecl *FD, const CallExpr *C) {
    const Expr *X = C->getArg(0);
    DimInfo A = eval(X);
    if (A.K == DimInfo::Poisoned)
      return A;
    std::string Name = FD->getName().str();
    switch (Rule) {
    case MathRule::Root2:
      return A.isKnown() ? named(A.D.pow(Rational(1, 2)), C) : A;
    case MathRule::Root3:
      return A.isKnown() ? named(A.D.pow(Rational(1, 3)), C) : A;
    case MathRule::Power: {
      if (!A.isKnown() || C->getNumArgs() < 2 || A.D.isDimensionless())
        return A.isKnown() ? A : DimInfo();
      std::optional<Rational> P = constantExponent(C->getArg(1));
      if (!P) {
        report(C->getArg(1)->getExprLoc(), DiagID::err_dim_pow_exponent,
               {describe(A, X)});
        noteDeclared(A);
        return DimInfo::poisoned();
      }
      return named(A.D.pow(*P), C);
    }
    case MathRule::Keep:
      return A;
    case MathRule::Product: {
      if (C->getNumArgs() < 2)
        return {};
      DimInfo B = eval(C->getArg(1));
      if (B.K == DimInfo::Poisoned)
        return B;
      if (!A.isNumber() || !B.isNumber())
        return {};
      return named(A.D * B.D, C);
    }
    case MathRule::Direction:
      return A.isNumber() ? DimInfo::known(Dimension()) : DimInfo();
    case MathRule::Equal:
    case MathRule::Atan2: {
      if (C->getNumArgs() >= 2) {
        const Expr *Y = C->getArg(1);
        DimInfo B = eval(Y);
        if (B.K == DimInfo::Poisoned)
          return B;
        if (A.isKnown() && B.isKnown() && A.D != B.D) {
          report(Y->getExprLoc(), DiagID::err_dim_equal_args,
                 {Name, describe(A, X), describe(B, Y)});
          noteDeclared(A);
          noteDeclared(B);
          return DimInfo::poisoned();
        }
        if (Rule == MathRule::Equal && !A.isKnown())
          A = B;
      }
      if (Rule == MathRule::Atan2)
        return DimInfo::known(Dimension());
      return A;
    }
    case MathRule::Dimensionless:
      if (A.isKnown() && !A.D.isDimensionless()) {
        report(X->getExprLoc(), DiagID::err_dim_dimensionless_arg,
               {Name, describe(A, X)});
        noteDeclared(A);
        return DimInfo::poisoned();
      }
      return A.isNumber() ? DimInfo::known(Dimension()) : DimInfo();
    case MathRule::None:
      break;
    }
    return {};
  }

  static bool isLiteralZero(const Expr *E) {
    E = E->IgnoreParenImpCasts();
    if (const auto *I = dyn_cast<IntegerLiteral>(E))
      return I->getValue() == 0;
    if (const auto *F = dyn_cast<FloatingLiteral>(E))
      return F->getValue().isZero();
    if (const auto *C = dyn_cast<CXXConstructExpr>(E))
      return C->getNumArgs() == 1 && isLiteralZero(C->getArg(0));
    return false;
  }

  std::optional<Rational> constantExponent(const Expr *E) {
    Expr::EvalResult R;
    if (!E->EvaluateAsRValue(R, AST) || R.HasSideEffects)
      return std::nullopt;
    double V;
    if (R.Val.isInt())
      V = static_cast<double>(R.Val.getInt().getExtValue());
    else if (R.Val.isFloat())
      V = R.Val.getFloat().convertToDouble();
    else
      return std::nullopt;
    // Exact small fractions: 2, -1, 0.5, 1/3 (as far as a double holds it).
    for (long Den = 1; Den <= 12; ++Den) {
      double Num = V * static_cast<double>(Den);
      if (std::fabs(Num - std::round(Num)) < 1e-9 && std::fabs(Num) < 1e6)
        return Rational(static_cast<long>(std::lround(Num)), Den);
    }
    return std::nullopt;
  }

  /// The dimension a function with a deduced return type returns: that of
  /// its first return statement with a known one.
  DimInfo deducedReturn(const FunctionDecl *FD) {
    // An instantiation's declared type is the deduced one; its pattern's
    // says 'auto'.
    const FunctionDecl *Pattern = FD->getTemplateInstantiationPattern();
    if (!FD->hasBody() ||
        (!FD->getDeclaredReturnType()->getContainedDeducedType() &&
         !(Pattern &&
           Pattern->getDeclaredReturnType()->getContainedDeducedType())))
      return {};
    auto It = Deduced.find(FD);
    if (It != Deduced.end())
      return It->second;
    Deduced[FD] = DimInfo(); // recursion guard
    struct Finder : RecursiveASTVisitor<Finder> {
      std::vector<const ReturnStmt *> Returns;
      bool VisitReturnStmt(ReturnStmt *RS) {
        Returns.push_back(RS);
        return true;
      }
      bool TraverseLambdaExpr(LambdaExpr *) { return true; }
    } F;
    F.TraverseStmt(FD->getBody());
    DimInfo R;
    for (const ReturnStmt *RS : F.Returns) {
      DimInfo I = eval(RS->getRetValue());
      if (I.isKnown()) {
        R = I;
        break;
      }
    }
    Deduced[FD] = R;
    return R;
  }

  /// Each argument against its parameter's declared dimension.
  template <typename CallT> void checkArguments(const CallT *C) {
    const FunctionDecl *FD = nullptr;
    const FunctionProtoType *Proto = nullptr;
    std::string Name;
    if constexpr (std::is_same_v<CXXConstructExpr, CallT>) {
      FD = C->getConstructor();
    } else {
      FD = C->getDirectCallee();
      if (!FD) {
        // Through a pointer or a reference to a function: its parameter
        // types, and the callee as written for a name.
        QualType T = C->getCallee()->getType();
        if (const auto *B =
                dyn_cast<BinaryOperator>(C->getCallee()->IgnoreParens()))
          if (B->isPtrMemOp()) // (o.*pm)(x): the member pointer's type
            T = B->getRHS()->getType();
        if (const auto *P = T->getAs<PointerType>())
          T = P->getPointeeType();
        else if (const auto *M = T->getAs<MemberPointerType>())
          T = M->getPointeeType();
        Proto = T->getAs<FunctionProtoType>();
        Name = text(C->getCallee());
      }
    }
    if (FD)
      Name = FD->getNameAsString();
    else if (!Proto)
      return;
    unsigned NumParams = FD ? FD->getNumParams() : Proto->getNumParams();
    unsigned Skip = 0;
    // A member operator's first argument is the object itself.
    if (isa<CXXOperatorCallExpr>(C) && isa_and_nonnull<CXXMethodDecl>(FD))
      Skip = 1;
    for (unsigned I = Skip; I < C->getNumArgs(); ++I) {
      unsigned P = I - Skip;
      if (P >= NumParams)
        break;
      const Expr *Arg = C->getArg(I);
      if (isa<CXXDefaultArgExpr>(Arg))
        continue;
      QualType ParamType =
          FD ? FD->getParamDecl(P)->getType() : Proto->getParamType(P);
      if (std::optional<Declared> Target = declared(ParamType))
        checkValue(Arg, *Target, DiagID::err_dim_argument,
                   {std::to_string(P + 1), Name});
    }
  }

  //===--------------------------------------------------------------------===//
  // Messages
  //===--------------------------------------------------------------------===//

  /// The expression as written, shortened.
  std::string text(const Expr *E) {
    // In a macro: the argument as written, or the innermost use of a macro
    // that holds all of it.
    CharSourceRange Range = CharSourceRange::getTokenRange(E->getSourceRange());
    CharSourceRange R = Lexer::makeFileCharRange(Range, SM, AST.getLangOpts());
    while (R.isInvalid() &&
           (Range.getBegin().isMacroID() || Range.getEnd().isMacroID())) {
      SourceLocation Begin = Range.getBegin(), End = Range.getEnd();
      // Up one level: a macro argument to where it is written, a token of
      // a macro's body to the use of the macro.
      auto Up = [&](SourceLocation L, bool IsEnd) {
        if (!L.isMacroID())
          return L;
        if (SM.isMacroArgExpansion(L))
          return SM.getImmediateSpellingLoc(L);
        CharSourceRange Use = SM.getImmediateExpansionRange(L);
        return IsEnd ? Use.getEnd() : Use.getBegin();
      };
      Begin = Up(Begin, false);
      End = Up(End, true);
      Range = CharSourceRange::getTokenRange(Begin, End);
      R = Lexer::makeFileCharRange(Range, SM, AST.getLangOpts());
    }
    if (R.isInvalid())
      R = SM.getExpansionRange(E->getSourceRange());
    std::string S = Lexer::getSourceText(R, SM, AST.getLangOpts()).str();
    std::string Out;
    for (char C : S) {
      if (C == '\n' || C == '\t' || C == '\r')
        C = ' ';
      if (C == ' ' && !Out.empty() && Out.back() == ' ')
        continue;
      Out.push_back(C);
    }
    if (Out.size() > 40)
      Out = Out.substr(0, 37) + "...";
    return Out.empty() ? "expression" : Out;
  }

  /// "'Length' [L]" when the value's type declares its dimension, else the
  /// expression as written: "'m * a' [MLT-2]".
  std::string describe(const DimInfo &I, const Expr *E) {
    std::string D = " [" + I.D.str() + "]";
    std::vector<const Expr *> Wrappers;
    const Expr *Value = peel(E, Wrappers);
    const CXXRecordDecl *Type =
        Value->getType().getNonReferenceType()->getAsCXXRecordDecl();
    if (I.Record && Type && Type->getDefinition() == I.Record &&
        (I.Record->getIdentifier() || I.Record->getTypedefNameForAnonDecl()))
      return "'" + className(I.Record) + "'" + D;
    return "'" + text(Value) + "'" + D;
  }

  std::string describeDeclared(const Declared &T) {
    std::string Name = T.Record ? className(T.Record) : "(anonymous)";
    return "'" + Name + "' [" + T.D.str() + "]";
  }

  void reportConvert(SourceLocation Loc, const DimInfo &From, const Expr *E,
                     const Declared &To) {
    report(Loc, DiagID::err_dim_convert,
           {describe(From, E), describeDeclared(To)});
    noteDeclared(From);
    noteDeclared(To);
  }
  void reportConvert(SourceLocation Loc, const DimInfo &From, const Expr *E,
                     const DimInfo &To) {
    Declared T;
    T.D = To.D;
    T.Record = To.Record;
    T.Alias = To.Alias;
    reportConvert(Loc, From, E, T);
  }

  /// The comparison of an eventgraph guard whose operator is at \p Loc:
  /// the subtraction the pre-pass wrote for it (\p Lowered), or the
  /// comparison as written.
  const GuardComparison *guardAt(SourceLocation Loc, bool Lowered) const {
    const PrepassResult &P = Ctx.prepass();
    if (P.GuardComparisons.empty() || Loc.isInvalid())
      return nullptr;
    SourceLocation FileLoc = SM.getFileLoc(Loc);
    if (SM.getFileID(FileLoc) != SM.getMainFileID())
      return nullptr;
    unsigned Out = SM.getFileOffset(FileLoc);
    if (P.Lowered.Map.isVerbatim(Out) == Lowered)
      return nullptr; // the user's own '-', or a comparison ocepp wrote
    unsigned In = P.Lowered.Map.toOriginal(Out);
    for (const GuardComparison &G : P.GuardComparisons)
      if (G.Offset == In)
        return &G;
    return nullptr;
  }

  static std::string shortGuard(const std::string &G) {
    return G.size() > 60 ? G.substr(0, 57) + "..." : G;
  }

  void report(SourceLocation Loc, DiagID ID, llvm::ArrayRef<std::string> Args) {
    // A template instantiated many times reports its error once: the
    // instantiations share its code's locations (each use of a macro has
    // locations of its own).
    LastReported = Reported.insert(Loc.getRawEncoding()).second;
    if (!LastReported)
      return;
    NotedThisTime.clear();
    Ctx.report(ID, Loc, Args);
  }

  void noteDeclared(const DimInfo &I) {
    if (I.isKnown() && I.Alias && I.Record)
      note(I.Record, I.D, I.Alias);
  }
  void noteDeclared(const Declared &T) {
    if (T.Alias && T.Record)
      note(T.Record, T.D, T.Alias);
  }
  void note(const CXXRecordDecl *RD, const Dimension &D,
            const TypeAliasDecl *Alias) {
    if (!LastReported || !NotedThisTime.insert(Alias).second)
      return;
    const auto *Owner = dyn_cast<CXXRecordDecl>(Alias->getDeclContext());
    if (Owner && Owner != RD)
      Ctx.report(DiagID::note_dim_inherited, Alias->getLocation(),
                 {className(RD), D.str(), className(Owner)});
    else
      Ctx.report(DiagID::note_dim_declared, Alias->getLocation(),
                 {className(RD), D.str()});
  }

  /// The class's name, its typedef's for an unnamed one, or "(anonymous)".
  static std::string className(const CXXRecordDecl *RD) {
    if (RD->getIdentifier())
      return RD->getName().str();
    if (const TypedefNameDecl *TD = RD->getTypedefNameForAnonDecl())
      return TD->getName().str();
    return "(anonymous)";
  }

  AnalysisContext &Ctx;
  ASTContext &AST;
  const SourceManager &SM;
  bool Strict;
  IdentifierInfo *AliasName;
  std::vector<const FunctionDecl *> Functions;
  /// Each expression's result, an index into Results.
  llvm::DenseMap<const Expr *, unsigned> Memo;
  /// Results[K] for each Kind K is that kind's plain result (no dimension,
  /// record or alias); the rest are appended by remember().
  std::vector<DimInfo> Results = {DimInfo(), DimInfo::literal(),
                                  DimInfo::known(Dimension()),
                                  DimInfo::poisoned()};
  llvm::DenseMap<const CXXRecordDecl *, std::optional<Declared>> Records;
  llvm::DenseMap<const ValueDecl *, DimInfo> Inferred;
  llvm::DenseMap<const FunctionDecl *, DimInfo> Deduced;
  llvm::DenseSet<unsigned> Reported;
  llvm::DenseSet<const TypeAliasDecl *> NotedThisTime;
  bool LastReported = false;
};

} // namespace

void DimensionCheck::run(AnalysisContext &Ctx) {
  Checker C(Ctx, Strict);
  C.TraverseDecl(Ctx.ast().getTranslationUnitDecl());
}

} // namespace ocepp

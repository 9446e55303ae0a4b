//===- SequencedSubsystems.cpp - A pipeline of stages ---------------------===//

#include "oce/partitioning/SequencedSubsystems.h"

namespace oce {

void SequencedSubsystems::addStage(std::string Name, StageFunction F) {
  if (Name.empty())
    throw Error("SequencedSubsystems: a stage needs a name");
  for (const std::string &N : Names)
    if (N == Name)
      throw Error("SequencedSubsystems: two stages named '" + Name + "'");
  Names.push_back(std::move(Name));
  Stages.push_back(std::move(F));
}

SequencedResult SequencedSubsystems::solve(const OCE_Object &Input) {
  return std::move(pipeline({&Input}, nullptr).front());
}

std::vector<SequencedResult>
SequencedSubsystems::solve(const std::vector<const OCE_Object *> &In) {
  return pipeline(In, nullptr);
}

std::vector<SequencedResult>
SequencedSubsystems::solve(const std::vector<const OCE_Object *> &In,
                           ThreadPool &Pool) {
  return pipeline(In, Pool.insideWorker() ? nullptr : &Pool);
}

std::vector<SequencedResult>
SequencedSubsystems::pipeline(const std::vector<const OCE_Object *> &In,
                              ThreadPool *Pool) {
  if (Stages.empty())
    throw Error("SequencedSubsystems: no stages to solve");
  for (std::size_t I = 0; I < In.size(); ++I)
    if (!In[I])
      throw Error("SequencedSubsystems: input " + std::to_string(I) +
                  " is null");
  const std::size_t N = In.size(), K = Stages.size();
  std::vector<SequencedResult> Out(N);
  for (SequencedResult &R : Out) {
    R.Stages.resize(K);
    R.Names = Names;
  }
  auto Step = [&](std::size_t I, std::size_t S) {
    const OCE_Object &X = S == 0 ? *In[I] : *Out[I].Stages[S - 1];
    Out[I].Stages[S] = Stages[S](X);
  };
  // Wavefront W runs stage S on input W - S: each stage once, the inputs
  // reaching it in order, every stage's input finished one wave before.
  for (std::size_t W = 0; W + 1 < N + K; ++W) {
    std::vector<std::pair<std::size_t, std::size_t>> Wave; // (input, stage)
    for (std::size_t S = 0; S < K; ++S)
      if (W >= S && W - S < N)
        Wave.emplace_back(W - S, S);
    std::vector<std::exception_ptr> Thrown =
        runEach(Pool, Wave.size(), [&Step, &Wave](std::size_t J) {
          Step(Wave[J].first, Wave[J].second); // the wave still finishes
        });
    std::vector<SubsystemError::Failure> Failures;
    for (std::size_t J = 0; J < Wave.size(); ++J) {
      if (!Thrown[J])
        continue;
      Failures.push_back({"stage '" + Names[Wave[J].second] + "' of input " +
                              std::to_string(Wave[J].first),
                          Thrown[J], messageOf(Thrown[J])});
    }
    if (Failures.empty())
      continue;
    std::string What = "sequenced subsystems failed:";
    for (const SubsystemError::Failure &F : Failures)
      What += " " + F.Subsystem + ": " + F.Message + ";";
    What.pop_back();
    throw SubsystemError(What, std::move(Failures));
  }
  return Out;
}

} // namespace oce

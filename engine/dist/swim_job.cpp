#include "dist/swim_job.h"

#include <nlohmann/json.hpp>

#include "dist/task_farm.h"
#include "dist/wire.h"
#include "genome/creature_file.h"

namespace evo::dist {

std::string encode_genome(const Genome& g) {
  Creature c;
  c.genome = g;
  return creature_to_json(c).dump();
}

Genome decode_genome(const std::string& bytes) { return creature_from_json_text(bytes, "rank 0's genome").genome; }

std::string encode_swim_score(const SwimScore& s) { return WireWriter().pod(s).take(); }

SwimScore decode_swim_score(const std::string& bytes) {
  WireReader in(bytes);
  const SwimScore s = in.pod<SwimScore>();
  if (!in.done()) throw std::runtime_error("a swim score of unexpected size arrived");
  return s;
}

std::string evaluate_swim_item(const std::string& context, const std::string& item) {
  WireReader in(context);
  const SwimTrial trial = in.pod<SwimTrial>();
  return encode_swim_score(evaluate_genome(decode_genome(item), trial));
}

std::vector<SwimScore> MpiEvaluator::evaluate(const std::vector<const Genome*>& genomes, const SwimTrial& trial,
                                              const std::function<void(size_t)>& on_progress) {
  FarmJob job;
  job.kind = kSwimJob;
  job.context = WireWriter().pod(trial).take();
  job.count = genomes.size();
  job.encode_item = [&](size_t i) { return encode_genome(*genomes[i]); };
  job.evaluate_local = [&](size_t i) { return encode_swim_score(evaluate_genome(*genomes[i], trial)); };
  const std::vector<std::string> bytes = farm_.run(job, on_progress);
  std::vector<SwimScore> scores;
  scores.reserve(bytes.size());
  for (const std::string& b : bytes) scores.push_back(decode_swim_score(b));
  return scores;
}

int MpiEvaluator::concurrency() const { return farm_.concurrency(); }

}  // namespace evo::dist

#include "core/classify/method.hpp"

#include <gtest/gtest.h>

#include "core/classify/make_classifier.hpp"

using namespace insoled::core;

TEST(classifier_method, every_name_parses_back_to_its_method) {
  for (classifier_method m : all_methods) EXPECT_EQ(parse_method(method_name(m)), m);
}

TEST(classifier_method, names_that_are_not_exactly_a_method_are_refused) {
  for (const char* bad : {"", "svm", "ANN", "cop-w", "tam ", "copw"}) EXPECT_EQ(parse_method(bad), std::nullopt) << bad;
}

// Training sets a method's post-filter through the same filter_of that the daemon reads it with:
// each method has its own slot, and the mutable and the const form name the same one.
TEST(classifier_method, filter_of_names_one_slot_per_method_for_training_and_the_daemon_alike) {
  model m;
  std::size_t d = 2;
  for (classifier_method method : all_methods) filter_of(m, method).min_duration_samples = d++;
  EXPECT_EQ(m.tam_filter.min_duration_samples, 2u);
  EXPECT_EQ(m.cop_w_filter.min_duration_samples, 3u);
  EXPECT_EQ(m.ann_filter.min_duration_samples, 4u);
  const model& read = m;
  for (classifier_method method : all_methods) EXPECT_EQ(&filter_of(read, method), &filter_of(m, method));
  EXPECT_EQ(&factors_of(read, classifier_method::cop_w), &m.cop_w_factors);
  EXPECT_EQ(&factors_of(read, classifier_method::ann), &m.factors);
}

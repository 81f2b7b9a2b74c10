#pragma once
// The water-quality topic: georeferenced samples, reliable and transient-local.

#include <string>

#include "WaterQualitySample.h"
#include "WaterQualitySamplePubSubTypes.h"
#include "dds/topic.hpp"
#include "output/georeferenced_sample.hpp"

namespace sf {

msg::WaterQualitySample to_message(const GeoreferencedSample& sample, const std::string& vessel);
GeoreferencedSample from_message(const msg::WaterQualitySample& message);

using WaterQualityWriter = TopicWriter<msg::WaterQualitySample, msg::WaterQualitySamplePubSubType>;
using WaterQualityReader = TopicReader<msg::WaterQualitySample, msg::WaterQualitySamplePubSubType>;

/// The QoS every water-quality writer and reader uses.
inline TopicQos water_quality_qos(int history_depth) { return TopicQos{true, history_depth, true}; }

}  // namespace sf

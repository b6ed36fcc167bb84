#include "vk/descriptors.h"

#include "vk/check.h"
#include "vk/vk_objects.h"

#include <stdexcept>

namespace lookout::gpu {

namespace {

constexpr uint32_t kSetsPerPool = 64;

}  // namespace

PipelineBindings::PipelineBindings(const Context& ctx, VkPipelineBindPoint point,
                                   VkShaderStageFlags stages,
                                   std::initializer_list<Binding> bindings,
                                   uint32_t pushConstantBytes, std::source_location where)
    : ctx_(ctx), point_(point), stages_(stages), bindings_(bindings) {
  push_ = ctx.features.pushDescriptors && bindings_.size() <= ctx.maxPushDescriptors;
  std::vector<VkDescriptorSetLayoutBinding> layout;
  std::vector<VkDescriptorUpdateTemplateEntry> entries;
  for (size_t i = 0; i < bindings_.size(); ++i) {
    layout.push_back(layoutBinding(bindings_[i].binding, bindings_[i].type, stages));
    entries.push_back({bindings_[i].binding, 0, 1, bindings_[i].type,
                       i * sizeof(VkDescriptorBufferInfo), sizeof(VkDescriptorBufferInfo)});
  }
  setLayout_ = makeSetLayout(ctx, layout,
                             push_ ? VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR : 0,
                             siteName("set layout", where));
  const VkPushConstantRange constants = {stages, 0, pushConstantBytes};
  const std::string layoutName = siteName("pipeline layout", where);
  layout_ = pushConstantBytes ? makePipelineLayout(ctx, {setLayout_}, {constants}, layoutName)
                              : makePipelineLayout(ctx, {setLayout_}, {}, layoutName);
  VkDescriptorUpdateTemplateCreateInfo info = {
      VK_STRUCTURE_TYPE_DESCRIPTOR_UPDATE_TEMPLATE_CREATE_INFO};
  info.descriptorUpdateEntryCount = uint32_t(entries.size());
  info.pDescriptorUpdateEntries = entries.data();
  info.templateType = push_ ? VK_DESCRIPTOR_UPDATE_TEMPLATE_TYPE_PUSH_DESCRIPTORS_KHR
                            : VK_DESCRIPTOR_UPDATE_TEMPLATE_TYPE_DESCRIPTOR_SET;
  info.descriptorSetLayout = setLayout_;
  info.pipelineBindPoint = point;
  info.pipelineLayout = layout_;
  info.set = 0;
  template_ = makeObject<vk::DescriptorUpdateTemplate>(
      ctx, vkCreateDescriptorUpdateTemplate, "vkCreateDescriptorUpdateTemplate", info,
      VK_OBJECT_TYPE_DESCRIPTOR_UPDATE_TEMPLATE, siteName("update template", where));
}

VkDescriptorSet PipelineBindings::nextSet() const {
  const uint64_t recording = ctx_.recordings.load(std::memory_order_relaxed);
  if (recording != recording_) {
    // The last recording's sets are no longer in use: its submission was waited for.
    for (const vk::DescriptorPool& pool : pools_)
      VK_CHECK(vkResetDescriptorPool(ctx_.device, pool, 0));
    recording_ = recording;
    used_ = 0;
  }
  const size_t pool = used_ / kSetsPerPool;
  if (pool == pools_.size()) {
    uint32_t storage = 0, uniform = 0;
    for (const Binding& b : bindings_)
      (b.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER ? uniform : storage) += kSetsPerPool;
    std::vector<VkDescriptorPoolSize> sizes;
    if (storage) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storage});
    if (uniform) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniform});
    pools_.push_back(makeDescriptorPool(ctx_, kSetsPerPool, sizes, "fallback descriptor pool"));
  }
  ++used_;
  return allocateSet(ctx_.device, pools_[pool], setLayout_);
}

void PipelineBindings::bind(VkCommandBuffer cmd,
                            std::span<const VkDescriptorBufferInfo> buffers) const {
  if (buffers.size() != bindings_.size())
    throw std::logic_error("PipelineBindings::bind: " + std::to_string(buffers.size()) +
                           " buffers for " + std::to_string(bindings_.size()) + " bindings");
  if (push_) {
    ctx_.cmdPushDescriptorSetWithTemplate(cmd, template_, layout_, 0, buffers.data());
    return;
  }
  const VkDescriptorSet set = nextSet();
  vkUpdateDescriptorSetWithTemplate(ctx_.device, set, template_, buffers.data());
  vkCmdBindDescriptorSets(cmd, point_, layout_, 0, 1, &set, 0, nullptr);
}

void PipelineBindings::pushConstants(VkCommandBuffer cmd, const void* data, uint32_t bytes) const {
  vkCmdPushConstants(cmd, layout_, stages_, 0, bytes, data);
}

}  // namespace lookout::gpu

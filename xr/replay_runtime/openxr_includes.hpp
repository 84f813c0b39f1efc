#pragma once
// OpenXR headers as the runtime needs them. Debian 1.0.20 installs no
// loader_interfaces.h, so the loader <-> runtime negotiation types are
// declared here, as the OpenXR loader specification defines them.
// Vulkan comes first: openxr_platform.h declares XR_KHR_vulkan_enable2's
// types only with XR_USE_GRAPHICS_API_VULKAN and <vulkan/vulkan.h> seen.

#include <vulkan/vulkan.h>

#define XR_USE_GRAPHICS_API_VULKAN
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>
#include <openxr/openxr_reflection.h>

extern "C" {

enum XrLoaderInterfaceStructs {
  XR_LOADER_INTERFACE_STRUCT_UNINTIALIZED = 0,
  XR_LOADER_INTERFACE_STRUCT_LOADER_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_CREATE_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO,
};

#define XR_LOADER_INFO_STRUCT_VERSION 1
struct XrNegotiateLoaderInfo {
  XrLoaderInterfaceStructs structType;  // XR_LOADER_INTERFACE_STRUCT_LOADER_INFO
  uint32_t structVersion;               // XR_LOADER_INFO_STRUCT_VERSION
  size_t structSize;                    // sizeof(XrNegotiateLoaderInfo)
  uint32_t minInterfaceVersion;
  uint32_t maxInterfaceVersion;
  XrVersion minApiVersion;
  XrVersion maxApiVersion;
};

#define XR_RUNTIME_INFO_STRUCT_VERSION 1
struct XrNegotiateRuntimeRequest {
  XrLoaderInterfaceStructs structType;  // XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST
  uint32_t structVersion;               // XR_RUNTIME_INFO_STRUCT_VERSION
  size_t structSize;                    // sizeof(XrNegotiateRuntimeRequest)
  uint32_t runtimeInterfaceVersion;     // out
  XrVersion runtimeApiVersion;          // out
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;  // out
};

// The loader <-> runtime interface version this runtime speaks.
#define XR_CURRENT_LOADER_RUNTIME_VERSION 1

// The one export (ELF: default visibility under -fvisibility=hidden; Windows: exports.def lists
// it, and dllexport says so here too).
#ifdef _WIN32
#define HANDLOCO_RUNTIME_EXPORT __declspec(dllexport)
#else
#define HANDLOCO_RUNTIME_EXPORT __attribute__((visibility("default")))
#endif
HANDLOCO_RUNTIME_EXPORT XrResult xrNegotiateLoaderRuntimeInterface(
    const XrNegotiateLoaderInfo* loaderInfo, XrNegotiateRuntimeRequest* runtimeRequest);

}  // extern "C"

// A minimal action system: a recording has hands but no controllers, so
// actions exist and are checked (handles, types, call order) but are never
// active, bound to nothing, and their spaces never locatable. Enough for apps
// that set up controller input (hello_xr) to run unchanged.

#include <array>
#include <cstring>
#include <type_traits>

#include "runtime.hpp"

namespace handloco::replay_runtime {
namespace {

using Lock = std::lock_guard<std::mutex>;

// OpenXR's well-formed path: '/' first, no "//", no trailing '/', only
// lowercase letters, digits and -_./ (and "." / ".." are not components).
bool well_formed_path(std::string_view path) {
  if (path.empty() || path.size() >= XR_MAX_PATH_LENGTH || path.front() != '/' || path.back() == '/') return false;
  std::size_t component_start = 1;
  for (std::size_t i = 1; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      const std::string_view component = path.substr(component_start, i - component_start);
      if (component.empty() || component == "." || component == "..") return false;
      component_start = i + 1;
      continue;
    }
    const char c = path[i];
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
  }
  return true;
}

// Action and action set names: one well-formed path component.
bool well_formed_name(const char* name, std::size_t max) {
  const std::size_t n = strnlen(name, max);
  if (n == 0 || n == max) return false;
  return well_formed_path(std::string("/") + std::string(name, n));
}

bool valid_path(const Instance& instance, XrPath path) {
  return path != XR_NULL_PATH && path <= instance.paths.size();
}

XrResult XRAPI_CALL string_to_path(XrInstance handle, const char* text, XrPath* path) {
  Lock lock(runtime_mutex());
  Instance* instance = find_instance(handle);
  if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (text == nullptr || path == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  const std::string_view view(text, strnlen(text, XR_MAX_PATH_LENGTH));
  if (!well_formed_path(view)) return XR_ERROR_PATH_FORMAT_INVALID;
  const std::string key(view);
  if (const auto found = instance->path_ids.find(key); found != instance->path_ids.end()) {
    *path = found->second;
    return XR_SUCCESS;
  }
  instance->paths.push_back(key);
  *path = instance->paths.size();
  instance->path_ids.emplace(key, *path);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL path_to_string(XrInstance handle, XrPath path, uint32_t capacity, uint32_t* count,
                                   char* buffer) {
  Lock lock(runtime_mutex());
  const Instance* instance = find_instance(handle);
  if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (!valid_path(*instance, path)) return XR_ERROR_PATH_INVALID;
  const std::string& text = instance->paths[path - 1];
  // The count includes the terminating NUL.
  return two_call(capacity, count, buffer, static_cast<uint32_t>(text.size() + 1),
                  [&](char& out, uint32_t i) { out = i < text.size() ? text[i] : '\0'; });
}

XrResult XRAPI_CALL create_action_set(XrInstance handle, const XrActionSetCreateInfo* info, XrActionSet* out) {
  Lock lock(runtime_mutex());
  Instance* instance = find_instance(handle);
  if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_ACTION_SET_CREATE_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (!well_formed_name(info->actionSetName, XR_MAX_ACTION_SET_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
  if (strnlen(info->localizedActionSetName, XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE) == 0) {
    return XR_ERROR_LOCALIZED_NAME_INVALID;
  }
  for (const auto& [raw, set] : instance->action_sets) {
    if (set->name == info->actionSetName) return XR_ERROR_NAME_DUPLICATED;
  }
  auto set = std::make_unique<ActionSet>();
  set->name = info->actionSetName;
  hand_out(instance->action_sets, std::move(set), out);
  return XR_SUCCESS;
}

// Drops the action spaces made from `set`'s actions (they would dangle).
void drop_action_spaces(Instance& instance, const ActionSet& set) {
  if (!instance.session) return;
  std::erase_if(instance.session->spaces, [&](const auto& entry) {
    return entry.second->action_space && entry.second->action != nullptr && entry.second->action->set == &set;
  });
}

XrResult XRAPI_CALL destroy_action_set(XrActionSet handle) {
  Lock lock(runtime_mutex());
  ActionSet* set = find_action_set(handle);
  if (set == nullptr) return XR_ERROR_HANDLE_INVALID;
  Instance& instance = *current_instance();
  drop_action_spaces(instance, *set);
  instance.action_sets.erase(set);  // with its actions
  return XR_SUCCESS;
}

bool known_action_type(XrActionType type) {
  return type == XR_ACTION_TYPE_BOOLEAN_INPUT || type == XR_ACTION_TYPE_FLOAT_INPUT ||
         type == XR_ACTION_TYPE_VECTOR2F_INPUT || type == XR_ACTION_TYPE_POSE_INPUT ||
         type == XR_ACTION_TYPE_VIBRATION_OUTPUT;
}

XrResult XRAPI_CALL create_action(XrActionSet handle, const XrActionCreateInfo* info, XrAction* out) {
  Lock lock(runtime_mutex());
  ActionSet* set = find_action_set(handle);
  if (set == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_ACTION_CREATE_INFO ||
      !known_action_type(info->actionType) || (info->countSubactionPaths > 0 && info->subactionPaths == nullptr)) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  if (!well_formed_name(info->actionName, XR_MAX_ACTION_NAME_SIZE)) return XR_ERROR_PATH_FORMAT_INVALID;
  if (strnlen(info->localizedActionName, XR_MAX_LOCALIZED_ACTION_NAME_SIZE) == 0) {
    return XR_ERROR_LOCALIZED_NAME_INVALID;
  }
  const Instance& instance = *current_instance();
  for (uint32_t i = 0; i < info->countSubactionPaths; ++i) {
    if (!valid_path(instance, info->subactionPaths[i])) return XR_ERROR_PATH_INVALID;
  }
  for (const auto& [raw, action] : set->actions) {
    if (action->name == info->actionName) return XR_ERROR_NAME_DUPLICATED;
  }
  auto action = std::make_unique<Action>();
  action->set = set;
  action->name = info->actionName;
  action->type = info->actionType;
  hand_out(set->actions, std::move(action), out);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroy_action(XrAction handle) {
  Lock lock(runtime_mutex());
  Action* action = find_action(handle);
  if (action == nullptr) return XR_ERROR_HANDLE_INVALID;
  Instance& instance = *current_instance();
  if (instance.session) {
    std::erase_if(instance.session->spaces, [&](const auto& entry) { return entry.second->action == action; });
  }
  action->set->actions.erase(action);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL suggest_bindings(XrInstance handle, const XrInteractionProfileSuggestedBinding* suggested) {
  Lock lock(runtime_mutex());
  const Instance* instance = find_instance(handle);
  if (instance == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (suggested == nullptr || suggested->type != XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING ||
      suggested->countSuggestedBindings == 0 || suggested->suggestedBindings == nullptr) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (!valid_path(*instance, suggested->interactionProfile)) return XR_ERROR_PATH_INVALID;
  for (uint32_t i = 0; i < suggested->countSuggestedBindings; ++i) {
    const XrActionSuggestedBinding& binding = suggested->suggestedBindings[i];
    const Action* action = find_action(binding.action);
    if (action == nullptr) return XR_ERROR_HANDLE_INVALID;
    if (action->set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
    if (!valid_path(*instance, binding.binding)) return XR_ERROR_PATH_INVALID;
  }
  return XR_SUCCESS;  // any well-formed profile: nothing will ever be bound anyway
}

XrResult XRAPI_CALL attach_action_sets(XrSession handle, const XrSessionActionSetsAttachInfo* info) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO || info->countActionSets == 0 ||
      info->actionSets == nullptr) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  if (session->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  for (uint32_t i = 0; i < info->countActionSets; ++i) {
    if (find_action_set(info->actionSets[i]) == nullptr) return XR_ERROR_HANDLE_INVALID;
  }
  for (uint32_t i = 0; i < info->countActionSets; ++i) find_action_set(info->actionSets[i])->attached = true;
  session->attached = true;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL get_current_interaction_profile(XrSession handle, XrPath top_level,
                                                    XrInteractionProfileState* state) {
  Lock lock(runtime_mutex());
  const Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (state == nullptr || state->type != XR_TYPE_INTERACTION_PROFILE_STATE) return XR_ERROR_VALIDATION_FAILURE;
  if (!valid_path(*current_instance(), top_level)) return XR_ERROR_PATH_INVALID;
  if (!session->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  state->interactionProfile = XR_NULL_PATH;  // no controller is there
  return XR_SUCCESS;
}

XrResult XRAPI_CALL sync_actions(XrSession handle, const XrActionsSyncInfo* info) {
  Lock lock(runtime_mutex());
  const Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_ACTIONS_SYNC_INFO ||
      (info->countActiveActionSets > 0 && info->activeActionSets == nullptr)) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  for (uint32_t i = 0; i < info->countActiveActionSets; ++i) {
    const ActionSet* set = find_action_set(info->activeActionSets[i].actionSet);
    if (set == nullptr) return XR_ERROR_HANDLE_INVALID;
    if (!set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  }
  if (session->state != XR_SESSION_STATE_FOCUSED) return XR_SESSION_NOT_FOCUSED;
  return XR_SUCCESS;
}

// The checks every xrGetActionState* makes; the action or an error.
XrResult check_state_query(XrSession handle, const XrActionStateGetInfo* info, XrActionType type,
                           const void* state) {
  if (find_session(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || state == nullptr || info->type != XR_TYPE_ACTION_STATE_GET_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  const Action* action = find_action(info->action);
  if (action == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (!action->set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (action->type != type) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (info->subactionPath != XR_NULL_PATH && !valid_path(*current_instance(), info->subactionPath)) {
    return XR_ERROR_PATH_INVALID;
  }
  return XR_SUCCESS;
}

// Every xrGetActionState*: a recording has no controllers, so after the
// checks the state reads inactive, at rest, never changed.
template <typename State, XrStructureType StateType, XrActionType ActionType>
XrResult XRAPI_CALL get_state(XrSession handle, const XrActionStateGetInfo* info, State* state) {
  Lock lock(runtime_mutex());
  if (state != nullptr && state->type != StateType) return XR_ERROR_VALIDATION_FAILURE;
  if (const XrResult r = check_state_query(handle, info, ActionType, state); XR_FAILED(r)) return r;
  if constexpr (!std::is_same_v<State, XrActionStatePose>) {
    state->currentState = {};
    state->changedSinceLastSync = XR_FALSE;
    state->lastChangeTime = 0;
  }
  state->isActive = XR_FALSE;
  return XR_SUCCESS;
}
constexpr auto get_boolean = get_state<XrActionStateBoolean, XR_TYPE_ACTION_STATE_BOOLEAN, XR_ACTION_TYPE_BOOLEAN_INPUT>;
constexpr auto get_float = get_state<XrActionStateFloat, XR_TYPE_ACTION_STATE_FLOAT, XR_ACTION_TYPE_FLOAT_INPUT>;
constexpr auto get_vector2f =
    get_state<XrActionStateVector2f, XR_TYPE_ACTION_STATE_VECTOR2F, XR_ACTION_TYPE_VECTOR2F_INPUT>;
constexpr auto get_pose = get_state<XrActionStatePose, XR_TYPE_ACTION_STATE_POSE, XR_ACTION_TYPE_POSE_INPUT>;

XrResult XRAPI_CALL create_action_space(XrSession handle, const XrActionSpaceCreateInfo* info, XrSpace* out) {
  Lock lock(runtime_mutex());
  Session* session = find_session(handle);
  if (session == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || out == nullptr || info->type != XR_TYPE_ACTION_SPACE_CREATE_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  Action* action = find_action(info->action);
  if (action == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (action->type != XR_ACTION_TYPE_POSE_INPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (info->subactionPath != XR_NULL_PATH && !valid_path(*current_instance(), info->subactionPath)) {
    return XR_ERROR_PATH_INVALID;
  }
  auto space = std::make_unique<Space>();
  space->action_space = true;
  space->action = action;
  space->offset = from_xr(info->poseInActionSpace);
  hand_out(session->spaces, std::move(space), out);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL enumerate_bound_sources(XrSession handle, const XrBoundSourcesForActionEnumerateInfo* info,
                                            uint32_t capacity, uint32_t* count, XrPath* sources) {
  Lock lock(runtime_mutex());
  if (find_session(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  const Action* action = find_action(info->action);
  if (action == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (!action->set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  return two_call(capacity, count, sources, 0u, [](XrPath&, uint32_t) {});  // bound to nothing
}

XrResult XRAPI_CALL get_localized_name(XrSession handle, const XrInputSourceLocalizedNameGetInfo* info,
                                       uint32_t capacity, uint32_t* count, char* buffer) {
  Lock lock(runtime_mutex());
  if (find_session(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO) {
    return XR_ERROR_VALIDATION_FAILURE;
  }
  // No source is ever bound, so no path names one: the app asked about nothing.
  if (!valid_path(*current_instance(), info->sourcePath)) return XR_ERROR_PATH_INVALID;
  return two_call(capacity, count, buffer, 1u, [](char& out, uint32_t) { out = '\0'; });  // an empty name
}

XrResult check_haptic_action(XrSession handle, const XrHapticActionInfo* info) {
  if (find_session(handle) == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_HAPTIC_ACTION_INFO) return XR_ERROR_VALIDATION_FAILURE;
  const Action* action = find_action(info->action);
  if (action == nullptr) return XR_ERROR_HANDLE_INVALID;
  if (!action->set->attached) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (action->type != XR_ACTION_TYPE_VIBRATION_OUTPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL apply_haptic(XrSession handle, const XrHapticActionInfo* info, const XrHapticBaseHeader* haptic) {
  Lock lock(runtime_mutex());
  if (haptic == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  return check_haptic_action(handle, info);  // no controller to vibrate
}

XrResult XRAPI_CALL stop_haptic(XrSession handle, const XrHapticActionInfo* info) {
  Lock lock(runtime_mutex());
  return check_haptic_action(handle, info);
}

}  // namespace

PFN_xrVoidFunction action_function(std::string_view name) {
  static const std::array<NamedFunction, 19> table = {{
      HANDLOCO_FUNCTION(xrStringToPath, string_to_path),
      HANDLOCO_FUNCTION(xrPathToString, path_to_string),
      HANDLOCO_FUNCTION(xrCreateActionSet, create_action_set),
      HANDLOCO_FUNCTION(xrDestroyActionSet, destroy_action_set),
      HANDLOCO_FUNCTION(xrCreateAction, create_action),
      HANDLOCO_FUNCTION(xrDestroyAction, destroy_action),
      HANDLOCO_FUNCTION(xrSuggestInteractionProfileBindings, suggest_bindings),
      HANDLOCO_FUNCTION(xrAttachSessionActionSets, attach_action_sets),
      HANDLOCO_FUNCTION(xrGetCurrentInteractionProfile, get_current_interaction_profile),
      HANDLOCO_FUNCTION(xrGetActionStateBoolean, get_boolean),
      HANDLOCO_FUNCTION(xrGetActionStateFloat, get_float),
      HANDLOCO_FUNCTION(xrGetActionStateVector2f, get_vector2f),
      HANDLOCO_FUNCTION(xrGetActionStatePose, get_pose),
      HANDLOCO_FUNCTION(xrSyncActions, sync_actions),
      HANDLOCO_FUNCTION(xrEnumerateBoundSourcesForAction, enumerate_bound_sources),
      HANDLOCO_FUNCTION(xrGetInputSourceLocalizedName, get_localized_name),
      HANDLOCO_FUNCTION(xrApplyHapticFeedback, apply_haptic),
      HANDLOCO_FUNCTION(xrStopHapticFeedback, stop_haptic),
      HANDLOCO_FUNCTION(xrCreateActionSpace, create_action_space),
  }};
  return find_function(table, name);
}

}  // namespace handloco::replay_runtime

#include "transport/channels.h"

#include <cstdlib>
#include <stdexcept>

namespace rig::transport {

const char* ChannelTypeName(std::string_view channel) {
  if (channel == kWorldStateChannel) return "lcmt_world_state";
  if (channel == kSceneDescriptionChannel) return "lcmt_scene_description";
  if (channel == kOperatorCommandChannel) return "lcmt_operator_command";
  if (channel == kEventsChannel) return "lcmt_alarm";
  if (channel == kHeartbeatChannel) return "lcmt_heartbeat";
  if (channel == kInstructorCommandChannel) return "lcmt_instructor_command";
  if (channel == kSessionNoticeChannel) return "lcmt_session_notice";
  if (channel == kInstructorEventsChannel) return "lcmt_alarm";
  if (channel == kInputJournalChannel) return "lcmt_input";
  return nullptr;
}

std::string DefaultLcmUrl() { return kDefaultLcmUrl; }

namespace {
bool StartsWith(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}
}  // namespace

int LcmUrlTtl(const std::string& url) {
  if (!StartsWith(url, "udpm://") && !StartsWith(url, "mpudpm://")) return 0;
  const size_t query = url.find('?');
  if (query == std::string::npos) return 0;
  // Options are "key=value" separated by '&'; the last ttl wins, as in LCM's parser.
  int ttl = 0;
  size_t start = query + 1;
  while (start <= url.size()) {
    size_t end = url.find('&', start);
    if (end == std::string::npos) end = url.size();
    const std::string option = url.substr(start, end - start);
    if (StartsWith(option, "ttl=")) {
      const std::string value = option.substr(4);
      if (value.empty() || value.size() > 3 ||
          value.find_first_not_of("0123456789") != std::string::npos) {
        return -1;
      }
      ttl = std::stoi(value);
    }
    start = end + 1;
  }
  return ttl;
}

bool CheckLcmUrl(const std::string& url, std::string* why) {
  const int ttl = LcmUrlTtl(url);
  if (ttl >= 0 && ttl <= 1) return true;
  if (why != nullptr) {
    *why = "LCM URL '" + url + "': " +
           (ttl < 0 ? std::string("the ttl option is not a number")
                    : "ttl=" + std::to_string(ttl) + " would route packets off the segment") +
           "; allowed: ttl=0 (this host) or ttl=1 (private LAN segment)";
  }
  return false;
}

std::string ResolveLcmUrl(const std::string& flag_url) {
  std::string url = flag_url;
  if (url.empty()) {
    const char* environment = std::getenv("LCM_DEFAULT_URL");
    url = (environment != nullptr && environment[0] != '\0') ? environment : kDefaultLcmUrl;
  }
  std::string why;
  if (!CheckLcmUrl(url, &why)) throw std::invalid_argument(why);
  return url;
}

}  // namespace rig::transport

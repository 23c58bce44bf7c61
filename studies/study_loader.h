// Loads and validates a study file. Every problem is an InputError "file:line:col: message",
// raised before any work is done; problems that do not stop a study are warnings.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "studies/study.h"
#include "studies/yaml_archive.h"

namespace throwcam {

struct LoadedStudy {
  Study study;                        // study.source holds where each field came from
  std::vector<std::string> warnings;  // "file:line:col: warning: ..."
};

LoadedStudy LoadStudy(const std::string& path);
// `file_name` only names the source in messages.
LoadedStudy LoadStudyFromString(const std::string& text, const std::string& file_name);

// Cross-field checks with the locations of the fields involved: camera poses, the launch
// before the catch plane, cameras in the ball's path (errors) and cameras that see none of
// the nominal flight (warnings).
void ValidateStudy(LoadedStudy& loaded);

// The checks of a study's cameras section (unique names, a pose, not inside a keep-out), for
// any list of camera specs: `where(path)` gives the place of "<section>[i].<field>".
void CheckCameraSpecs(const std::vector<CameraSpec>& cameras,
                      const std::vector<KeepOutBox>& keep_out, const std::string& section,
                      const std::function<SourceLocation(const std::string&)>& where);

// "no camera named 'C9' in the study (cameras: C1, C2)".
std::string UnknownCameraMessage(const Study& study, const std::string& name);

// The resolved study: every parameter after defaults, as YAML.
std::string ResolvedStudyYaml(const Study& study);

}  // namespace throwcam

// throwcam's private files: the image-codecs module (studies/image_codecs.h) and the
// executable of the prediction commands (app/), which the throwcam executable, the test
// programs and the Python module find at run time. They live in lib/throwcam/: in the build
// tree under its top folder, installed under the prefix (/usr/lib/throwcam/ for the .deb).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace throwcam {

// The folders looked in, first first: lib/throwcam/ beside the folder of the executable or
// shared object that holds `code` (build/app/throwcam, build/tests/x_test and
// /usr/bin/throwcam each sit one folder below their tree's top), or its own folder when it is
// one (throwcam-predict), then the install prefix's.
std::vector<std::filesystem::path> PrivateFolders(const void* code);
// The same for the object at `object` (a canonical path).
std::vector<std::filesystem::path> PrivateFoldersOf(const std::filesystem::path& object);
// The first of PrivateFolders(code) that holds `name`: its path, or empty when none does.
std::filesystem::path FindPrivateFile(const std::string& name, const void* code);
// The folders, for a message that says where `name` was looked for.
std::string PrivateFoldersText(const void* code);

}  // namespace throwcam

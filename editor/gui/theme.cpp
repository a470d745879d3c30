#include "editor/gui/theme.hpp"

#include <imgui.h>

#include <filesystem>

namespace gac::editor {

namespace {

const char* const kFontCandidates[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
};

void loadFont(float pixel_size) {
  ImGuiIO& io = ImGui::GetIO();
  for (const char* path : kFontCandidates) {
    std::error_code error;
    if (std::filesystem::exists(path, error) && io.Fonts->AddFontFromFileTTF(path, pixel_size)) return;
  }
  ImFontConfig config;
  config.SizePixels = pixel_size;
  io.Fonts->AddFontDefault(&config);
}

ImVec4 rgb(int r, int g, int b, float a = 1.0f) { return ImVec4(r / 255.0f, g / 255.0f, b / 255.0f, a); }

}  // namespace

void applyEditorTheme(float pixel_size) {
  loadFont(pixel_size);
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.ChildRounding = 3.0f;
  style.FrameRounding = 3.0f;
  style.PopupRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.TabRounding = 3.0f;
  style.ScrollbarRounding = 3.0f;
  style.WindowBorderSize = 1.0f;
  style.FrameBorderSize = 0.0f;
  style.WindowPadding = ImVec2(8, 8);
  style.FramePadding = ImVec2(6, 4);
  style.ItemSpacing = ImVec2(8, 5);
  style.IndentSpacing = 16.0f;
  style.ScrollbarSize = 13.0f;

  ImVec4* c = style.Colors;
  const ImVec4 accent = rgb(66, 130, 215);
  c[ImGuiCol_Text] = rgb(222, 224, 228);
  c[ImGuiCol_TextDisabled] = rgb(128, 132, 140);
  c[ImGuiCol_WindowBg] = rgb(34, 36, 40);
  c[ImGuiCol_ChildBg] = rgb(30, 32, 36);
  c[ImGuiCol_PopupBg] = rgb(38, 40, 45, 0.98f);
  c[ImGuiCol_Border] = rgb(20, 21, 24);
  c[ImGuiCol_FrameBg] = rgb(48, 51, 57);
  c[ImGuiCol_FrameBgHovered] = rgb(58, 62, 70);
  c[ImGuiCol_FrameBgActive] = rgb(64, 70, 82);
  // Panels resize along their inner edge; the corner grip shows only under the mouse.
  c[ImGuiCol_ResizeGrip] = rgb(0, 0, 0, 0.0f);
  c[ImGuiCol_TitleBg] = rgb(26, 27, 30);
  c[ImGuiCol_TitleBgActive] = rgb(26, 27, 30);
  c[ImGuiCol_MenuBarBg] = rgb(28, 29, 33);
  c[ImGuiCol_ScrollbarBg] = rgb(30, 32, 36);
  c[ImGuiCol_CheckMark] = accent;
  c[ImGuiCol_SliderGrab] = accent;
  c[ImGuiCol_SliderGrabActive] = rgb(96, 156, 235);
  c[ImGuiCol_Button] = rgb(54, 58, 66);
  c[ImGuiCol_ButtonHovered] = rgb(66, 72, 84);
  c[ImGuiCol_ButtonActive] = rgb(52, 100, 170);
  c[ImGuiCol_Header] = rgb(48, 78, 122);
  c[ImGuiCol_HeaderHovered] = rgb(58, 92, 142);
  c[ImGuiCol_HeaderActive] = rgb(66, 110, 170);
  c[ImGuiCol_Separator] = rgb(50, 53, 60);
  c[ImGuiCol_Tab] = rgb(40, 43, 49);
  c[ImGuiCol_TabHovered] = rgb(66, 110, 170);
  c[ImGuiCol_TabActive] = rgb(52, 86, 136);
  c[ImGuiCol_PlotLines] = accent;
  c[ImGuiCol_PlotHistogram] = accent;
  c[ImGuiCol_TextSelectedBg] = rgb(66, 130, 215, 0.4f);
  c[ImGuiCol_ModalWindowDimBg] = rgb(10, 10, 12, 0.55f);
}

}  // namespace gac::editor

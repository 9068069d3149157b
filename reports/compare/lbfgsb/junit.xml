<?xml version='1.0' encoding='utf-8'?>
<testsuites tests="2633" failures="17" errors="0" skipped="0">
  <testsuite name="ocp-verify" tests="2633" failures="17" errors="0" skipped="0">
    <properties>
      <property name="revision" value="95709ce924d1" />
      <property name="versions" value="python=3.11.7 numpy=2.4.6 scipy=1.17.1 numba=0.68.1 casadi=3.8.2 cvxpy=1.9.3 clarabel=0.11.1" />
      <property name="machine" value="x86_64 Linux cores=2" />
      <property name="suite" value="default" />
      <property name="seed" value="0" />
      <property name="families" value="(all)" />
      <property name="audited" value="lbfgsb" />
      <property name="reference" value="ipopt" />
      <property name="config" value="(defaults)" />
      <property name="config_fingerprint" value="70164e28c7800c2a" />
    </properties>
    <testcase classname="paper.fig1" name="consistency[lbfgsb]" time="0.375934">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="consistency[ipopt]" time="0.009860">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_paper[lbfgsb]" time="0.375934">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_ipopt[ipopt]" time="0.009860">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="second_order[lbfgsb]" time="0.375934">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="second_order[ipopt]" time="0.009860">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="reference_agreement[ipopt+fatrop]" time="0.001917">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="best_known[best_known]" time="0.024880">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="consistency[lbfgsb]" time="0.105034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="consistency[ipopt]" time="0.004711">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_paper[lbfgsb]" time="0.105034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_ipopt[ipopt]" time="0.004711">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="second_order[lbfgsb]" time="0.105034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="second_order[ipopt]" time="0.004711">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="reference_agreement[ipopt+fatrop]" time="0.001515">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="best_known[best_known]" time="0.110476">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="consistency[lbfgsb]" time="0.585739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="consistency[ipopt]" time="0.005491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_paper[lbfgsb]" time="0.585739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_ipopt[ipopt]" time="0.005491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="second_order[lbfgsb]" time="0.585739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="second_order[ipopt]" time="0.005491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="reference_agreement[ipopt+fatrop]" time="0.002119">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="best_known[best_known]" time="0.061228">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="consistency[lbfgsb]" time="0.047147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="consistency[ipopt]" time="0.013016">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_paper[lbfgsb]" time="0.047147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_ipopt[ipopt]" time="0.013016">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="second_order[lbfgsb]" time="0.047147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="second_order[ipopt]" time="0.013016">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="reference_agreement[ipopt+fatrop]" time="0.008699">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="best_known[best_known]" time="0.006904">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="consistency[lbfgsb]" time="0.000957">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="consistency[ipopt]" time="0.009325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_paper[lbfgsb]" time="0.000957">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_ipopt[ipopt]" time="0.009325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="second_order[lbfgsb]" time="0.000957">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="second_order[ipopt]" time="0.009325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="reference_agreement[ipopt+fatrop]" time="0.003169">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="best_known[best_known]" time="0.001874">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="consistency[lbfgsb]" time="0.000888">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="consistency[ipopt]" time="0.008548">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_paper[lbfgsb]" time="0.000888">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_ipopt[ipopt]" time="0.008548">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="second_order[lbfgsb]" time="0.000888">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="second_order[ipopt]" time="0.008548">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="reference_agreement[ipopt+fatrop]" time="0.000896">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="best_known[best_known]" time="0.005963">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="consistency[lbfgsb]" time="0.000928">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="consistency[ipopt]" time="0.010589">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_paper[lbfgsb]" time="0.000928">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_ipopt[ipopt]" time="0.010589">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="second_order[lbfgsb]" time="0.000928">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="second_order[ipopt]" time="0.010589">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="reference_agreement[ipopt+fatrop]" time="0.001142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="best_known[best_known]" time="0.001977">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="consistency[lbfgsb]" time="0.000874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="consistency[ipopt]" time="0.008096">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_paper[lbfgsb]" time="0.000874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_ipopt[ipopt]" time="0.008096">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="second_order[lbfgsb]" time="0.000874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="second_order[ipopt]" time="0.008096">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="reference_agreement[ipopt+fatrop]" time="0.006499">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="best_known[best_known]" time="0.001995">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="consistency[lbfgsb]" time="0.002903">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="consistency[ipopt]" time="0.003918">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_paper[lbfgsb]" time="0.002903">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_ipopt[ipopt]" time="0.003918">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="second_order[lbfgsb]" time="0.002903">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="second_order[ipopt]" time="0.003918">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="reference_agreement[ipopt+fatrop]" time="0.001883">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="best_known[best_known]" time="0.002294">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="consistency[lbfgsb]" time="0.068811">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="consistency[ipopt]" time="0.008343">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_paper[lbfgsb]" time="0.068811">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_ipopt[ipopt]" time="0.008343">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="second_order[lbfgsb]" time="0.068811">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="second_order[ipopt]" time="0.008343">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="reference_agreement[ipopt+fatrop]" time="0.005338">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="best_known[best_known]" time="0.024889">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="consistency[lbfgsb]" time="0.133481">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="consistency[ipopt]" time="0.011824">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_paper[lbfgsb]" time="0.133481">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_ipopt[ipopt]" time="0.011824">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="second_order[lbfgsb]" time="0.133481">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="second_order[ipopt]" time="0.011824">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="reference_agreement[ipopt+fatrop]" time="0.003325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="best_known[best_known]" time="0.054095">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="consistency[lbfgsb]" time="0.005288">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="consistency[ipopt]" time="0.004770">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_paper[lbfgsb]" time="0.005288">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_ipopt[ipopt]" time="0.004770">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="second_order[lbfgsb]" time="0.005288">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="second_order[ipopt]" time="0.004770">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="reference_agreement[ipopt+fatrop]" time="0.002052">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="best_known[best_known]" time="0.061508">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="consistency[lbfgsb]" time="0.003109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="consistency[ipopt]" time="0.012348">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_paper[lbfgsb]" time="0.003109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_ipopt[ipopt]" time="0.012348">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="second_order[lbfgsb]" time="0.003109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="second_order[ipopt]" time="0.012348">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="reference_agreement[ipopt+fatrop]" time="0.006856">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="best_known[best_known]" time="0.233030">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="consistency[lbfgsb]" time="0.007624">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="consistency[ipopt]" time="0.015828">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_paper[lbfgsb]" time="0.007624">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_ipopt[ipopt]" time="0.015828">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="second_order[lbfgsb]" time="0.007624">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="second_order[ipopt]" time="0.015828">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="reference_agreement[ipopt+fatrop]" time="0.006274">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="best_known[best_known]" time="0.363791">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="consistency[lbfgsb]" time="0.000515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="consistency[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_paper[lbfgsb]" time="0.000515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_ipopt[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="second_order[lbfgsb]" time="0.000515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="second_order[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="reference_agreement[ipopt+fatrop]" time="0.000619">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="global_convex[lbfgsb]" time="0.000515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="global_convex[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="best_known[best_known]" time="0.005409">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="consistency[lbfgsb]" time="0.272551">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="consistency[ipopt]" time="0.007796">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_paper[lbfgsb]" time="0.272551">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_ipopt[ipopt]" time="0.007796">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="second_order[lbfgsb]" time="0.272551">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="second_order[ipopt]" time="0.007796">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="reference_agreement[ipopt+fatrop]" time="0.003812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="global_convex[lbfgsb]" time="0.272551">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="global_convex[ipopt]" time="0.007796">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="best_known[best_known]" time="0.001580">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="consistency[lbfgsb]" time="0.085131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="consistency[ipopt]" time="0.004379">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_paper[lbfgsb]" time="0.085131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_ipopt[ipopt]" time="0.004379">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="second_order[lbfgsb]" time="0.085131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="second_order[ipopt]" time="0.004379">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="reference_agreement[ipopt+fatrop]" time="0.006404">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="global_convex[lbfgsb]" time="0.085131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="global_convex[ipopt]" time="0.004379">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="best_known[best_known]" time="0.001402">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="consistency[lbfgsb]" time="0.234129">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="consistency[ipopt]" time="0.007280">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_paper[lbfgsb]" time="0.234129">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_ipopt[ipopt]" time="0.007280">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="second_order[lbfgsb]" time="0.234129">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="second_order[ipopt]" time="0.007280">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="reference_agreement[ipopt+fatrop]" time="0.006133">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="global_convex[lbfgsb]" time="0.234129">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="global_convex[ipopt]" time="0.007280">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="best_known[best_known]" time="0.005112">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="consistency[lbfgsb]" time="0.004769">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="consistency[ipopt]" time="0.007441">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_paper[lbfgsb]" time="0.004769">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_ipopt[ipopt]" time="0.007441">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="second_order[lbfgsb]" time="0.004769">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="second_order[ipopt]" time="0.007441">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="reference_agreement[ipopt+fatrop]" time="0.000974">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="global_convex[lbfgsb]" time="0.004769">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="global_convex[ipopt]" time="0.007441">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="best_known[best_known]" time="0.001657">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="consistency[lbfgsb]" time="0.233071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="consistency[ipopt]" time="0.003065">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_paper[lbfgsb]" time="0.233071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_ipopt[ipopt]" time="0.003065">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="second_order[lbfgsb]" time="0.233071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="second_order[ipopt]" time="0.003065">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="reference_agreement[ipopt+fatrop]" time="0.001938">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="global_convex[lbfgsb]" time="0.233071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="global_convex[ipopt]" time="0.003065">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="best_known[best_known]" time="0.002023">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="consistency[lbfgsb]" time="0.013169">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="consistency[ipopt]" time="0.004656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_paper[lbfgsb]" time="0.013169">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_ipopt[ipopt]" time="0.004656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="second_order[lbfgsb]" time="0.013169">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="second_order[ipopt]" time="0.004656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="reference_agreement[ipopt+fatrop]" time="0.001056">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="global_convex[lbfgsb]" time="0.013169">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="global_convex[ipopt]" time="0.004656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="best_known[best_known]" time="0.005822">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="consistency[lbfgsb]" time="0.563079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="consistency[ipopt]" time="0.009057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_paper[lbfgsb]" time="0.563079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_ipopt[ipopt]" time="0.009057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="second_order[lbfgsb]" time="0.563079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="second_order[ipopt]" time="0.009057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="reference_agreement[ipopt+fatrop]" time="0.004174">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="global_convex[lbfgsb]" time="0.563079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="global_convex[ipopt]" time="0.009057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="best_known[best_known]" time="0.001142">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="consistency[lbfgsb]" time="0.000531">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="consistency[ipopt]" time="0.001970">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_paper[lbfgsb]" time="0.000531">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_ipopt[ipopt]" time="0.001970">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="second_order[lbfgsb]" time="0.000531">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="second_order[ipopt]" time="0.001970">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="reference_agreement[ipopt+fatrop]" time="0.005262">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="global_convex[lbfgsb]" time="0.000531">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="global_convex[ipopt]" time="0.001970">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="best_known[best_known]" time="0.001147">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="consistency[lbfgsb]" time="2.243704">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="consistency[ipopt]" time="0.008381">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_paper[lbfgsb]" time="2.243704">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_ipopt[ipopt]" time="0.008381">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="second_order[lbfgsb]" time="2.243704">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="second_order[ipopt]" time="0.008381">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="reference_agreement[ipopt+fatrop]" time="0.006250">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="global_convex[lbfgsb]" time="2.243704">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="global_convex[ipopt]" time="0.008381">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="best_known[best_known]" time="0.006532">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=2.244e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)" type="check_failed">first_solve_s=2.244e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)</failure>
    </testcase>
    <testcase classname="convex.convex-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="consistency[lbfgsb]" time="0.006175">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="consistency[ipopt]" time="0.001638">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_paper[lbfgsb]" time="0.006175">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_ipopt[ipopt]" time="0.001638">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="second_order[lbfgsb]" time="0.006175">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="second_order[ipopt]" time="0.001638">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="reference_agreement[ipopt+fatrop]" time="0.000885">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="global_convex[lbfgsb]" time="0.006175">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="global_convex[ipopt]" time="0.001638">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="best_known[best_known]" time="0.001586">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="consistency[lbfgsb]" time="0.083108">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="consistency[ipopt]" time="0.008522">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_paper[lbfgsb]" time="0.083108">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_ipopt[ipopt]" time="0.008522">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="second_order[lbfgsb]" time="0.083108">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="second_order[ipopt]" time="0.008522">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="reference_agreement[ipopt+fatrop]" time="0.001027">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="global_convex[lbfgsb]" time="0.083108">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="global_convex[ipopt]" time="0.008522">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="best_known[best_known]" time="0.002075">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="consistency[lbfgsb]" time="0.000510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="consistency[ipopt]" time="0.004612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_paper[lbfgsb]" time="0.000510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_ipopt[ipopt]" time="0.004612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="second_order[lbfgsb]" time="0.000510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="second_order[ipopt]" time="0.004612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="reference_agreement[ipopt+fatrop]" time="0.004134">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="global_convex[lbfgsb]" time="0.000510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="global_convex[ipopt]" time="0.004612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="best_known[best_known]" time="0.005621">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="consistency[lbfgsb]" time="0.015204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="consistency[ipopt]" time="0.007770">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_paper[lbfgsb]" time="0.015204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_ipopt[ipopt]" time="0.007770">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="second_order[lbfgsb]" time="0.015204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="second_order[ipopt]" time="0.007770">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="reference_agreement[ipopt+fatrop]" time="0.005515">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="global_convex[lbfgsb]" time="0.015204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="global_convex[ipopt]" time="0.007770">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="best_known[best_known]" time="0.006901">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="consistency[lbfgsb]" time="0.457173">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="consistency[ipopt]" time="0.007241">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_paper[lbfgsb]" time="0.457173">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_ipopt[ipopt]" time="0.007241">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="second_order[lbfgsb]" time="0.457173">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="second_order[ipopt]" time="0.007241">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="reference_agreement[ipopt+fatrop]" time="0.005314">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="global_convex[lbfgsb]" time="0.457173">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="global_convex[ipopt]" time="0.007241">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="best_known[best_known]" time="0.005880">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="consistency[lbfgsb]" time="0.360458">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="consistency[ipopt]" time="0.007921">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_paper[lbfgsb]" time="0.360458">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_ipopt[ipopt]" time="0.007921">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="second_order[lbfgsb]" time="0.360458">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="second_order[ipopt]" time="0.007921">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="reference_agreement[ipopt+fatrop]" time="0.005944">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="global_convex[lbfgsb]" time="0.360458">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="global_convex[ipopt]" time="0.007921">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="best_known[best_known]" time="0.002102">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="consistency[lbfgsb]" time="0.000534">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="consistency[ipopt]" time="0.006010">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_paper[lbfgsb]" time="0.000534">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_ipopt[ipopt]" time="0.006010">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="second_order[lbfgsb]" time="0.000534">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="second_order[ipopt]" time="0.006010">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="reference_agreement[ipopt+fatrop]" time="0.004892">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="global_convex[lbfgsb]" time="0.000534">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="global_convex[ipopt]" time="0.006010">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="best_known[best_known]" time="0.001124">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="consistency[lbfgsb]" time="0.007596">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="consistency[ipopt]" time="0.010626">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_paper[lbfgsb]" time="0.007596">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_ipopt[ipopt]" time="0.010626">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="second_order[lbfgsb]" time="0.007596">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="second_order[ipopt]" time="0.010626">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="reference_agreement[ipopt+fatrop]" time="0.000866">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="global_convex[lbfgsb]" time="0.007596">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="global_convex[ipopt]" time="0.010626">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="best_known[best_known]" time="0.001725">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="consistency[lbfgsb]" time="0.174078">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="consistency[ipopt]" time="0.007604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_paper[lbfgsb]" time="0.174078">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_ipopt[ipopt]" time="0.007604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="second_order[lbfgsb]" time="0.174078">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="second_order[ipopt]" time="0.007604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="reference_agreement[ipopt+fatrop]" time="0.001078">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="global_convex[lbfgsb]" time="0.174078">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="global_convex[ipopt]" time="0.007604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="best_known[best_known]" time="0.005686">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="consistency[lbfgsb]" time="0.272455">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="consistency[ipopt]" time="0.003135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_paper[lbfgsb]" time="0.272455">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_ipopt[ipopt]" time="0.003135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="second_order[lbfgsb]" time="0.272455">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="second_order[ipopt]" time="0.003135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="reference_agreement[ipopt+fatrop]" time="0.000891">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="global_convex[lbfgsb]" time="0.272455">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="global_convex[ipopt]" time="0.003135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="best_known[best_known]" time="0.006028">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="consistency[lbfgsb]" time="0.000631">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="consistency[ipopt]" time="0.006253">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_paper[lbfgsb]" time="0.000631">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_ipopt[ipopt]" time="0.006253">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="second_order[lbfgsb]" time="0.000631">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="second_order[ipopt]" time="0.006253">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="reference_agreement[ipopt+fatrop]" time="0.000868">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="global_convex[lbfgsb]" time="0.000631">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="global_convex[ipopt]" time="0.006253">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="best_known[best_known]" time="0.001431">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="consistency[lbfgsb]" time="0.018570">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="consistency[ipopt]" time="0.002737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_paper[lbfgsb]" time="0.018570">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_ipopt[ipopt]" time="0.002737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="second_order[lbfgsb]" time="0.018570">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="second_order[ipopt]" time="0.002737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="reference_agreement[ipopt+fatrop]" time="0.005387">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="global_convex[lbfgsb]" time="0.018570">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="global_convex[ipopt]" time="0.002737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="best_known[best_known]" time="0.006604">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="consistency[lbfgsb]" time="0.039297">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="consistency[ipopt]" time="0.005130">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_paper[lbfgsb]" time="0.039297">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_ipopt[ipopt]" time="0.005130">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="second_order[lbfgsb]" time="0.039297">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="second_order[ipopt]" time="0.005130">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="reference_agreement[ipopt+fatrop]" time="0.003016">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="global_convex[lbfgsb]" time="0.039297">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="global_convex[ipopt]" time="0.005130">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="best_known[best_known]" time="0.001575">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="consistency[lbfgsb]" time="0.042135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="consistency[ipopt]" time="0.009214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_paper[lbfgsb]" time="0.042135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_ipopt[ipopt]" time="0.009214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="second_order[lbfgsb]" time="0.042135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="second_order[ipopt]" time="0.009214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="reference_agreement[ipopt+fatrop]" time="0.002173">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="global_convex[lbfgsb]" time="0.042135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="global_convex[ipopt]" time="0.009214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="best_known[best_known]" time="0.006777">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="consistency[lbfgsb]" time="0.027211">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="consistency[ipopt]" time="0.009665">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_paper[lbfgsb]" time="0.027211">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_ipopt[ipopt]" time="0.009665">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="second_order[lbfgsb]" time="0.027211">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="second_order[ipopt]" time="0.009665">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="reference_agreement[ipopt+fatrop]" time="0.006493">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="best_known[best_known]" time="0.025019">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="consistency[lbfgsb]" time="0.010624">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="consistency[ipopt]" time="0.009301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_paper[lbfgsb]" time="0.010624">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_ipopt[ipopt]" time="0.009301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="second_order[lbfgsb]" time="0.010624">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="second_order[ipopt]" time="0.009301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="reference_agreement[ipopt+fatrop]" time="0.001523">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="best_known[best_known]" time="0.021964">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="consistency[lbfgsb]" time="0.113041">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="consistency[ipopt]" time="0.009863">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_paper[lbfgsb]" time="0.113041">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_ipopt[ipopt]" time="0.009863">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="second_order[lbfgsb]" time="0.113041">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="second_order[ipopt]" time="0.009863">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="reference_agreement[ipopt+fatrop]" time="0.001602">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="best_known[best_known]" time="0.036319">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="consistency[lbfgsb]" time="0.024046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="consistency[ipopt]" time="0.007854">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_paper[lbfgsb]" time="0.024046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_ipopt[ipopt]" time="0.007854">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="second_order[lbfgsb]" time="0.024046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="second_order[ipopt]" time="0.007854">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="reference_agreement[ipopt+fatrop]" time="0.001690">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="best_known[best_known]" time="0.050400">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="consistency[lbfgsb]" time="0.054739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="consistency[ipopt]" time="0.008687">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_paper[lbfgsb]" time="0.054739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_ipopt[ipopt]" time="0.008687">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="second_order[lbfgsb]" time="0.054739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="second_order[ipopt]" time="0.008687">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="reference_agreement[ipopt+fatrop]" time="0.005573">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="best_known[best_known]" time="0.051367">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="consistency[lbfgsb]" time="0.003969">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="consistency[ipopt]" time="0.002411">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_paper[lbfgsb]" time="0.003969">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_ipopt[ipopt]" time="0.002411">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="second_order[lbfgsb]" time="0.003969">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="second_order[ipopt]" time="0.002411">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="reference_agreement[ipopt+fatrop]" time="0.001075">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="best_known[best_known]" time="0.001709">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="consistency[lbfgsb]" time="0.078506">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="consistency[ipopt]" time="0.007750">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_paper[lbfgsb]" time="0.078506">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_ipopt[ipopt]" time="0.007750">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="second_order[lbfgsb]" time="0.078506">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="second_order[ipopt]" time="0.007750">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="reference_agreement[ipopt+fatrop]" time="0.003913">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="best_known[best_known]" time="0.025317">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="consistency[lbfgsb]" time="0.002752">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="consistency[ipopt]" time="0.010577">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_paper[lbfgsb]" time="0.002752">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_ipopt[ipopt]" time="0.010577">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="second_order[lbfgsb]" time="0.002752">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="second_order[ipopt]" time="0.010577">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="reference_agreement[ipopt+fatrop]" time="0.003161">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="best_known[best_known]" time="0.029860">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="consistency[lbfgsb]" time="0.129778">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="consistency[ipopt]" time="0.003479">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_paper[lbfgsb]" time="0.129778">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_ipopt[ipopt]" time="0.003479">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="second_order[lbfgsb]" time="0.129778">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="second_order[ipopt]" time="0.003479">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="reference_agreement[ipopt+fatrop]" time="0.001534">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="best_known[best_known]" time="0.014476">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="consistency[lbfgsb]" time="0.030640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="consistency[ipopt]" time="0.005384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_paper[lbfgsb]" time="0.030640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_ipopt[ipopt]" time="0.005384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="second_order[lbfgsb]" time="0.030640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="second_order[ipopt]" time="0.005384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="reference_agreement[ipopt+fatrop]" time="0.006219">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="best_known[best_known]" time="0.024491">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="consistency[lbfgsb]" time="0.002101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="consistency[ipopt]" time="0.008333">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_paper[lbfgsb]" time="0.002101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_ipopt[ipopt]" time="0.008333">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="second_order[lbfgsb]" time="0.002101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="second_order[ipopt]" time="0.008333">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="reference_agreement[ipopt+fatrop]" time="0.006348">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="best_known[best_known]" time="0.006477">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="consistency[lbfgsb]" time="0.028641">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="consistency[ipopt]" time="0.007517">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_paper[lbfgsb]" time="0.028641">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_ipopt[ipopt]" time="0.007517">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="second_order[lbfgsb]" time="0.028641">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="second_order[ipopt]" time="0.007517">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="reference_agreement[ipopt+fatrop]" time="0.007138">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="best_known[best_known]" time="0.006208">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="consistency[lbfgsb]" time="0.000931">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="consistency[ipopt]" time="0.005084">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_paper[lbfgsb]" time="0.000931">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_ipopt[ipopt]" time="0.005084">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="second_order[lbfgsb]" time="0.000931">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="second_order[ipopt]" time="0.005084">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="reference_agreement[ipopt+fatrop]" time="0.002723">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="best_known[best_known]" time="0.001735">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="consistency[lbfgsb]" time="0.002649">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="consistency[ipopt]" time="0.013267">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_paper[lbfgsb]" time="0.002649">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_ipopt[ipopt]" time="0.013267">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="second_order[lbfgsb]" time="0.002649">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="second_order[ipopt]" time="0.013267">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="reference_agreement[ipopt+fatrop]" time="0.001073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="best_known[best_known]" time="0.112999">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="consistency[lbfgsb]" time="0.121980">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="consistency[ipopt]" time="0.006728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_paper[lbfgsb]" time="0.121980">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_ipopt[ipopt]" time="0.006728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="second_order[lbfgsb]" time="0.121980">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="second_order[ipopt]" time="0.006728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="reference_agreement[ipopt+fatrop]" time="0.001744">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="best_known[best_known]" time="0.026032">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="consistency[lbfgsb]" time="0.000627">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="consistency[ipopt]" time="0.003812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_paper[lbfgsb]" time="0.000627">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_ipopt[ipopt]" time="0.003812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="second_order[lbfgsb]" time="0.000627">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="second_order[ipopt]" time="0.003812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="reference_agreement[ipopt+fatrop]" time="0.001300">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="best_known[best_known]" time="0.001962">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="consistency[lbfgsb]" time="0.014325">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="consistency[ipopt]" time="0.012714">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_paper[lbfgsb]" time="0.014325">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_ipopt[ipopt]" time="0.012714">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="second_order[lbfgsb]" time="0.014325">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="second_order[ipopt]" time="0.012714">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="reference_agreement[ipopt+fatrop]" time="0.006314">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="best_known[best_known]" time="0.030419">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="consistency[lbfgsb]" time="0.001668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="consistency[ipopt]" time="0.007591">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_paper[lbfgsb]" time="0.001668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_ipopt[ipopt]" time="0.007591">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="second_order[lbfgsb]" time="0.001668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="second_order[ipopt]" time="0.007591">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="reference_agreement[ipopt+fatrop]" time="0.001382">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="best_known[best_known]" time="0.002080">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="consistency[lbfgsb]" time="0.045762">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="consistency[ipopt]" time="0.005145">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_paper[lbfgsb]" time="0.045762">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_ipopt[ipopt]" time="0.005145">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="second_order[lbfgsb]" time="0.045762">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="second_order[ipopt]" time="0.005145">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="reference_agreement[ipopt+fatrop]" time="0.005582">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="best_known[best_known]" time="0.028646">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="consistency[lbfgsb]" time="0.092036">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="consistency[ipopt]" time="0.008376">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_paper[lbfgsb]" time="0.092036">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_ipopt[ipopt]" time="0.008376">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="second_order[lbfgsb]" time="0.092036">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="second_order[ipopt]" time="0.008376">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="reference_agreement[ipopt+fatrop]" time="0.001829">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="best_known[best_known]" time="0.177238">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="consistency[lbfgsb]" time="0.019285">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="consistency[ipopt]" time="0.008423">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_paper[lbfgsb]" time="0.019285">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_ipopt[ipopt]" time="0.008423">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="second_order[lbfgsb]" time="0.019285">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="second_order[ipopt]" time="0.008423">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="reference_agreement[ipopt+fatrop]" time="0.000857">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="best_known[best_known]" time="0.005827">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="consistency[lbfgsb]" time="0.000813">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="consistency[ipopt]" time="0.006727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_paper[lbfgsb]" time="0.000813">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_ipopt[ipopt]" time="0.006727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="second_order[lbfgsb]" time="0.000813">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="second_order[ipopt]" time="0.006727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="reference_agreement[ipopt+fatrop]" time="0.003211">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="best_known[best_known]" time="0.001678">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="consistency[lbfgsb]" time="0.008059">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="consistency[ipopt]" time="0.011646">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_paper[lbfgsb]" time="0.008059">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_ipopt[ipopt]" time="0.011646">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="second_order[lbfgsb]" time="0.008059">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="second_order[ipopt]" time="0.011646">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="reference_agreement[ipopt+fatrop]" time="0.003502">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="best_known[best_known]" time="0.058035">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="consistency[lbfgsb]" time="0.054586">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="consistency[ipopt]" time="0.005579">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_paper[lbfgsb]" time="0.054586">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_ipopt[ipopt]" time="0.005579">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="second_order[lbfgsb]" time="0.054586">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="second_order[ipopt]" time="0.005579">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="reference_agreement[ipopt+fatrop]" time="0.003689">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="best_known[best_known]" time="0.006497">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="consistency[lbfgsb]" time="0.092799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="consistency[ipopt]" time="0.010210">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_paper[lbfgsb]" time="0.092799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_ipopt[ipopt]" time="0.010210">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="second_order[lbfgsb]" time="0.092799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="second_order[ipopt]" time="0.010210">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="reference_agreement[ipopt+fatrop]" time="0.005772">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="best_known[best_known]" time="0.029893">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="consistency[lbfgsb]" time="0.119129">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="consistency[ipopt]" time="0.008735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_paper[lbfgsb]" time="0.119129">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_ipopt[ipopt]" time="0.008735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="second_order[lbfgsb]" time="0.119129">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="second_order[ipopt]" time="0.008735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="reference_agreement[ipopt+fatrop]" time="0.005159">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="best_known[best_known]" time="0.024761">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="consistency[lbfgsb]" time="0.126843">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="consistency[ipopt]" time="0.007350">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_paper[lbfgsb]" time="0.126843">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_ipopt[ipopt]" time="0.007350">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="second_order[lbfgsb]" time="0.126843">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="second_order[ipopt]" time="0.007350">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="reference_agreement[ipopt+fatrop]" time="0.001448">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="best_known[best_known]" time="0.031691">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="consistency[lbfgsb]" time="0.086856">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="consistency[ipopt]" time="0.007785">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_paper[lbfgsb]" time="0.086856">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_ipopt[ipopt]" time="0.007785">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="second_order[lbfgsb]" time="0.086856">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="second_order[ipopt]" time="0.007785">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="reference_agreement[ipopt+fatrop]" time="0.001535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="best_known[best_known]" time="0.052556">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="consistency[lbfgsb]" time="0.058389">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="consistency[ipopt]" time="0.010108">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_paper[lbfgsb]" time="0.058389">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_ipopt[ipopt]" time="0.010108">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="second_order[lbfgsb]" time="0.058389">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="second_order[ipopt]" time="0.010108">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="reference_agreement[ipopt+fatrop]" time="0.003270">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="best_known[best_known]" time="0.033634">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="consistency[lbfgsb]" time="0.007478">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="consistency[ipopt]" time="0.004636">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_paper[lbfgsb]" time="0.007478">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_ipopt[ipopt]" time="0.004636">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="second_order[lbfgsb]" time="0.007478">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="second_order[ipopt]" time="0.004636">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="reference_agreement[ipopt+fatrop]" time="0.005853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="best_known[best_known]" time="0.001825">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="consistency[lbfgsb]" time="0.064462">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="consistency[ipopt]" time="0.007103">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_paper[lbfgsb]" time="0.064462">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_ipopt[ipopt]" time="0.007103">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="second_order[lbfgsb]" time="0.064462">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="second_order[ipopt]" time="0.007103">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="reference_agreement[ipopt+fatrop]" time="0.006817">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="best_known[best_known]" time="0.024241">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="consistency[lbfgsb]" time="0.190383">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="consistency[ipopt]" time="0.007843">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_paper[lbfgsb]" time="0.190383">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_ipopt[ipopt]" time="0.007843">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="second_order[lbfgsb]" time="0.190383">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="second_order[ipopt]" time="0.007843">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="reference_agreement[ipopt+fatrop]" time="0.006557">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="best_known[best_known]" time="0.027825">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="consistency[lbfgsb]" time="0.024493">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="consistency[ipopt]" time="0.007996">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_paper[lbfgsb]" time="0.024493">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_ipopt[ipopt]" time="0.007996">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="second_order[lbfgsb]" time="0.024493">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="second_order[ipopt]" time="0.007996">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="reference_agreement[ipopt+fatrop]" time="0.008630">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="best_known[best_known]" time="0.034365">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="consistency[lbfgsb]" time="0.205907">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="consistency[ipopt]" time="0.006848">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_paper[lbfgsb]" time="0.205907">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_ipopt[ipopt]" time="0.006848">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="second_order[lbfgsb]" time="0.205907">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="second_order[ipopt]" time="0.006848">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="reference_agreement[ipopt+fatrop]" time="0.001438">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="best_known[best_known]" time="0.021443">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="consistency[lbfgsb]" time="0.046065">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="consistency[ipopt]" time="0.002385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_paper[lbfgsb]" time="0.046065">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_ipopt[ipopt]" time="0.002385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="second_order[lbfgsb]" time="0.046065">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="second_order[ipopt]" time="0.002385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="reference_agreement[ipopt+fatrop]" time="0.001083">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="best_known[best_known]" time="0.001769">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="consistency[lbfgsb]" time="0.016864">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="consistency[ipopt]" time="0.008671">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_paper[lbfgsb]" time="0.016864">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_ipopt[ipopt]" time="0.008671">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="second_order[lbfgsb]" time="0.016864">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="second_order[ipopt]" time="0.008671">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="reference_agreement[ipopt+fatrop]" time="0.001421">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="best_known[best_known]" time="0.001971">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="consistency[lbfgsb]" time="0.241420">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="consistency[ipopt]" time="0.006914">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_paper[lbfgsb]" time="0.241420">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_ipopt[ipopt]" time="0.006914">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="second_order[lbfgsb]" time="0.241420">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="second_order[ipopt]" time="0.006914">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="reference_agreement[ipopt+fatrop]" time="0.003570">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="best_known[best_known]" time="0.006271">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="consistency[lbfgsb]" time="0.335526">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="consistency[ipopt]" time="0.008473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_paper[lbfgsb]" time="0.335526">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_ipopt[ipopt]" time="0.008473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="second_order[lbfgsb]" time="0.335526">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="second_order[ipopt]" time="0.008473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="reference_agreement[ipopt+fatrop]" time="0.005380">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="best_known[best_known]" time="0.051260">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="consistency[lbfgsb]" time="0.069627">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="consistency[ipopt]" time="0.004865">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_paper[lbfgsb]" time="0.069627">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_ipopt[ipopt]" time="0.004865">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="second_order[lbfgsb]" time="0.069627">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="second_order[ipopt]" time="0.004865">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="reference_agreement[ipopt+fatrop]" time="0.001323">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="best_known[best_known]" time="0.042789">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="consistency[lbfgsb]" time="0.248917">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="consistency[ipopt]" time="0.008157">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_paper[lbfgsb]" time="0.248917">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_ipopt[ipopt]" time="0.008157">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="second_order[lbfgsb]" time="0.248917">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="second_order[ipopt]" time="0.008157">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="reference_agreement[ipopt+fatrop]" time="0.006355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="best_known[best_known]" time="0.006168">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="consistency[lbfgsb]" time="0.937467">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="consistency[ipopt]" time="0.008961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_paper[lbfgsb]" time="0.937467">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_ipopt[ipopt]" time="0.008961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="second_order[lbfgsb]" time="0.937467">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="second_order[ipopt]" time="0.008961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="reference_agreement[ipopt+fatrop]" time="0.001421">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="best_known[best_known]" time="0.016695">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="consistency[lbfgsb]" time="0.272088">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="consistency[ipopt]" time="0.008653">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_paper[lbfgsb]" time="0.272088">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_ipopt[ipopt]" time="0.008653">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="second_order[lbfgsb]" time="0.272088">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="second_order[ipopt]" time="0.008653">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="reference_agreement[ipopt+fatrop]" time="0.005625">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="best_known[best_known]" time="0.001990">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="consistency[lbfgsb]" time="0.015305">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="consistency[ipopt]" time="0.003312">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_paper[lbfgsb]" time="0.015305">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_ipopt[ipopt]" time="0.003312">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="second_order[lbfgsb]" time="0.015305">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="second_order[ipopt]" time="0.003312">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="reference_agreement[ipopt+fatrop]" time="0.001064">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="best_known[best_known]" time="0.012901">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="consistency[lbfgsb]" time="0.205643">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="consistency[ipopt]" time="0.007747">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_paper[lbfgsb]" time="0.205643">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_ipopt[ipopt]" time="0.007747">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="second_order[lbfgsb]" time="0.205643">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="second_order[ipopt]" time="0.007747">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="reference_agreement[ipopt+fatrop]" time="0.003174">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="best_known[best_known]" time="0.185099">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="consistency[lbfgsb]" time="0.024287">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="consistency[ipopt]" time="0.007443">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_paper[lbfgsb]" time="0.024287">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_ipopt[ipopt]" time="0.007443">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="second_order[lbfgsb]" time="0.024287">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="second_order[ipopt]" time="0.007443">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="reference_agreement[ipopt+fatrop]" time="0.005681">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="best_known[best_known]" time="0.005976">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="consistency[lbfgsb]" time="0.108234">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="consistency[ipopt]" time="0.009963">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_paper[lbfgsb]" time="0.108234">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_ipopt[ipopt]" time="0.009963">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="second_order[lbfgsb]" time="0.108234">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="second_order[ipopt]" time="0.009963">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="reference_agreement[ipopt+fatrop]" time="0.003013">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="best_known[best_known]" time="0.001963">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="consistency[lbfgsb]" time="0.080407">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="consistency[ipopt]" time="0.024564">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_paper[lbfgsb]" time="0.080407">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_ipopt[ipopt]" time="0.024564">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="second_order[lbfgsb]" time="0.080407">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="second_order[ipopt]" time="0.024564">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="reference_agreement[ipopt+fatrop]" time="0.004595">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="best_known[best_known]" time="0.055910">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="consistency[lbfgsb]" time="0.014093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="consistency[ipopt]" time="0.009815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_paper[lbfgsb]" time="0.014093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_ipopt[ipopt]" time="0.009815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="second_order[lbfgsb]" time="0.014093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="second_order[ipopt]" time="0.009815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="reference_agreement[ipopt+fatrop]" time="0.003031">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="best_known[best_known]" time="0.006499">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="consistency[lbfgsb]" time="0.014544">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="consistency[ipopt]" time="0.006613">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_paper[lbfgsb]" time="0.014544">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_ipopt[ipopt]" time="0.006613">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="second_order[lbfgsb]" time="0.014544">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="second_order[ipopt]" time="0.006613">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="reference_agreement[ipopt+fatrop]" time="0.006235">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="best_known[best_known]" time="0.002098">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="consistency[lbfgsb]" time="0.000609">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="consistency[ipopt]" time="0.007608">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_paper[lbfgsb]" time="0.000609">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_ipopt[ipopt]" time="0.007608">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="second_order[lbfgsb]" time="0.000609">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="second_order[ipopt]" time="0.007608">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="reference_agreement[ipopt+fatrop]" time="0.006538">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="best_known[best_known]" time="0.001936">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="consistency[lbfgsb]" time="0.022507">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="consistency[ipopt]" time="0.012467">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_paper[lbfgsb]" time="0.022507">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_ipopt[ipopt]" time="0.012467">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="second_order[lbfgsb]" time="0.022507">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="second_order[ipopt]" time="0.012467">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="reference_agreement[ipopt+fatrop]" time="0.001596">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="best_known[best_known]" time="0.025971">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="consistency[lbfgsb]" time="0.006962">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="consistency[ipopt]" time="0.011061">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_paper[lbfgsb]" time="0.006962">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_ipopt[ipopt]" time="0.011061">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="second_order[lbfgsb]" time="0.006962">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="second_order[ipopt]" time="0.011061">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="reference_agreement[ipopt+fatrop]" time="0.001630">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="best_known[best_known]" time="0.036433">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="consistency[lbfgsb]" time="0.137717">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="consistency[ipopt]" time="0.010390">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_paper[lbfgsb]" time="0.137717">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_ipopt[ipopt]" time="0.010390">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="second_order[lbfgsb]" time="0.137717">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="second_order[ipopt]" time="0.010390">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="reference_agreement[ipopt+fatrop]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="best_known[best_known]" time="0.017793">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="consistency[lbfgsb]" time="0.001990">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="consistency[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_paper[lbfgsb]" time="0.001990">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_ipopt[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="second_order[lbfgsb]" time="0.001990">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="second_order[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="reference_agreement[ipopt+fatrop]" time="0.000910">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="best_known[best_known]" time="0.001807">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="consistency[lbfgsb]" time="0.003873">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="consistency[ipopt]" time="0.002535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_paper[lbfgsb]" time="0.003873">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_ipopt[ipopt]" time="0.002535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="second_order[lbfgsb]" time="0.003873">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="second_order[ipopt]" time="0.002535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="reference_agreement[ipopt+fatrop]" time="0.001142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="best_known[best_known]" time="0.001808">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="consistency[lbfgsb]" time="0.168024">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="consistency[ipopt]" time="0.011703">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_paper[lbfgsb]" time="0.168024">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_ipopt[ipopt]" time="0.011703">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="second_order[lbfgsb]" time="0.168024">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="second_order[ipopt]" time="0.011703">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="reference_agreement[ipopt+fatrop]" time="0.004486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="best_known[best_known]" time="0.056626">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="consistency[lbfgsb]" time="0.033580">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="consistency[ipopt]" time="0.009832">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_paper[lbfgsb]" time="0.033580">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_ipopt[ipopt]" time="0.009832">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="second_order[lbfgsb]" time="0.033580">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="second_order[ipopt]" time="0.009832">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="reference_agreement[ipopt+fatrop]" time="0.008630">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="best_known[best_known]" time="0.016073">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="consistency[lbfgsb]" time="0.045418">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="consistency[ipopt]" time="0.008161">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_paper[lbfgsb]" time="0.045418">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_ipopt[ipopt]" time="0.008161">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="second_order[lbfgsb]" time="0.045418">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="second_order[ipopt]" time="0.008161">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="reference_agreement[ipopt+fatrop]" time="0.001870">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="best_known[best_known]" time="0.015170">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="consistency[lbfgsb]" time="0.024693">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="consistency[ipopt]" time="0.003187">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_paper[lbfgsb]" time="0.024693">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_ipopt[ipopt]" time="0.003187">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="second_order[lbfgsb]" time="0.024693">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="second_order[ipopt]" time="0.003187">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="reference_agreement[ipopt+fatrop]" time="0.001852">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="best_known[best_known]" time="0.013089">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="consistency[lbfgsb]" time="0.094799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="consistency[ipopt]" time="0.007662">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_paper[lbfgsb]" time="0.094799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_ipopt[ipopt]" time="0.007662">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="second_order[lbfgsb]" time="0.094799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="second_order[ipopt]" time="0.007662">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="reference_agreement[ipopt+fatrop]" time="0.005928">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="best_known[best_known]" time="0.006578">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="consistency[lbfgsb]" time="0.051497">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="consistency[ipopt]" time="0.005773">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_paper[lbfgsb]" time="0.051497">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_ipopt[ipopt]" time="0.005773">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="second_order[lbfgsb]" time="0.051497">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="second_order[ipopt]" time="0.005773">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="reference_agreement[ipopt+fatrop]" time="0.001483">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="best_known[best_known]" time="0.006411">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="consistency[lbfgsb]" time="0.367750">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="consistency[ipopt]" time="0.012958">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_paper[lbfgsb]" time="0.367750">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_ipopt[ipopt]" time="0.012958">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="second_order[lbfgsb]" time="0.367750">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="second_order[ipopt]" time="0.012958">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="reference_agreement[ipopt+fatrop]" time="0.001371">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="best_known[best_known]" time="0.044159">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="consistency[lbfgsb]" time="0.048976">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="consistency[ipopt]" time="0.007172">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_paper[lbfgsb]" time="0.048976">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_ipopt[ipopt]" time="0.007172">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="second_order[lbfgsb]" time="0.048976">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="second_order[ipopt]" time="0.007172">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="reference_agreement[ipopt+fatrop]" time="0.001337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="best_known[best_known]" time="0.003093">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="consistency[lbfgsb]" time="0.073644">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="consistency[ipopt]" time="0.012270">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_paper[lbfgsb]" time="0.073644">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_ipopt[ipopt]" time="0.012270">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="second_order[lbfgsb]" time="0.073644">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="second_order[ipopt]" time="0.012270">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="reference_agreement[ipopt+fatrop]" time="0.003203">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="best_known[best_known]" time="0.007193">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="consistency[lbfgsb]" time="0.067640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="consistency[ipopt]" time="0.010293">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_paper[lbfgsb]" time="0.067640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_ipopt[ipopt]" time="0.010293">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="second_order[lbfgsb]" time="0.067640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="second_order[ipopt]" time="0.010293">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="reference_agreement[ipopt+fatrop]" time="0.003552">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="best_known[best_known]" time="0.032514">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="consistency[lbfgsb]" time="0.112926">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="consistency[ipopt]" time="0.022204">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_paper[lbfgsb]" time="0.112926">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_ipopt[ipopt]" time="0.022204">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="second_order[lbfgsb]" time="0.112926">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="second_order[ipopt]" time="0.022204">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="reference_agreement[ipopt+fatrop]" time="0.004093">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="best_known[best_known]" time="0.012759">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="consistency[lbfgsb]" time="0.026247">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="consistency[ipopt]" time="0.008297">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_paper[lbfgsb]" time="0.026247">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_ipopt[ipopt]" time="0.008297">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="second_order[lbfgsb]" time="0.026247">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="second_order[ipopt]" time="0.008297">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="reference_agreement[ipopt+fatrop]" time="0.006992">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="best_known[best_known]" time="0.002761">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="consistency[lbfgsb]" time="0.008485">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="consistency[ipopt]" time="0.007834">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_paper[lbfgsb]" time="0.008485">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_ipopt[ipopt]" time="0.007834">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="second_order[lbfgsb]" time="0.008485">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="second_order[ipopt]" time="0.007834">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="reference_agreement[ipopt+fatrop]" time="0.005447">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="best_known[best_known]" time="0.065915">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="consistency[lbfgsb]" time="0.297716">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="consistency[ipopt]" time="0.007755">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_paper[lbfgsb]" time="0.297716">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_ipopt[ipopt]" time="0.007755">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="second_order[lbfgsb]" time="0.297716">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="second_order[ipopt]" time="0.007755">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="reference_agreement[ipopt+fatrop]" time="0.001415">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="best_known[best_known]" time="0.003870">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="consistency[lbfgsb]" time="0.004837">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="consistency[ipopt]" time="0.006055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_paper[lbfgsb]" time="0.004837">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_ipopt[ipopt]" time="0.006055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="second_order[lbfgsb]" time="0.004837">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="second_order[ipopt]" time="0.006055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="reference_agreement[ipopt+fatrop]" time="0.004963">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="best_known[best_known]" time="0.006013">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="consistency[lbfgsb]" time="0.037538">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="consistency[ipopt]" time="0.008637">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_paper[lbfgsb]" time="0.037538">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_ipopt[ipopt]" time="0.008637">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="second_order[lbfgsb]" time="0.037538">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="second_order[ipopt]" time="0.008637">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="reference_agreement[ipopt+fatrop]" time="0.001486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="best_known[best_known]" time="0.038490">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="consistency[lbfgsb]" time="0.019382">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="consistency[ipopt]" time="0.007491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_paper[lbfgsb]" time="0.019382">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_ipopt[ipopt]" time="0.007491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="second_order[lbfgsb]" time="0.019382">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="second_order[ipopt]" time="0.007491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="reference_agreement[ipopt+fatrop]" time="0.001566">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="best_known[best_known]" time="0.015713">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="consistency[lbfgsb]" time="0.246095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="consistency[ipopt]" time="0.002991">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_paper[lbfgsb]" time="0.246095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_ipopt[ipopt]" time="0.002991">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="second_order[lbfgsb]" time="0.246095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="second_order[ipopt]" time="0.002991">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="reference_agreement[ipopt+fatrop]" time="0.000891">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="global_convex[lbfgsb]" time="0.246095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="global_convex[ipopt]" time="0.002991">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="best_known[best_known]" time="0.001803">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="consistency[lbfgsb]" time="1.450214">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="consistency[ipopt]" time="0.003711">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_paper[lbfgsb]" time="1.450214">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_ipopt[ipopt]" time="0.003711">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="second_order[lbfgsb]" time="1.450214">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="second_order[ipopt]" time="0.003711">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="reference_agreement[ipopt+fatrop]" time="0.001072">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="best_known[best_known]" time="0.001756">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=1.450e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)" type="check_failed">first_solve_s=1.450e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)</failure>
    </testcase>
    <testcase classname="double_integrator.di-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="consistency[lbfgsb]" time="0.180765">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="consistency[ipopt]" time="0.008448">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_paper[lbfgsb]" time="0.180765">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_ipopt[ipopt]" time="0.008448">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="second_order[lbfgsb]" time="0.180765">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="second_order[ipopt]" time="0.008448">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="reference_agreement[ipopt+fatrop]" time="0.007881">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="best_known[best_known]" time="0.005939">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="consistency[lbfgsb]" time="0.088023">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="consistency[ipopt]" time="0.008334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_paper[lbfgsb]" time="0.088023">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_ipopt[ipopt]" time="0.008334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="second_order[lbfgsb]" time="0.088023">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="second_order[ipopt]" time="0.008334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="reference_agreement[ipopt+fatrop]" time="0.003692">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="best_known[best_known]" time="0.035091">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="consistency[lbfgsb]" time="0.006951">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="consistency[ipopt]" time="0.004941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_paper[lbfgsb]" time="0.006951">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_ipopt[ipopt]" time="0.004941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="second_order[lbfgsb]" time="0.006951">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="second_order[ipopt]" time="0.004941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="reference_agreement[ipopt+fatrop]" time="0.000784">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="best_known[best_known]" time="0.001624">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="consistency[lbfgsb]" time="0.061619">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="consistency[ipopt]" time="0.007768">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_paper[lbfgsb]" time="0.061619">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_ipopt[ipopt]" time="0.007768">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="second_order[lbfgsb]" time="0.061619">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="second_order[ipopt]" time="0.007768">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="reference_agreement[ipopt+fatrop]" time="0.001371">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="best_known[best_known]" time="0.041849">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="consistency[lbfgsb]" time="0.586791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="consistency[ipopt]" time="0.014451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_paper[lbfgsb]" time="0.586791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_ipopt[ipopt]" time="0.014451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="second_order[lbfgsb]" time="0.586791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="second_order[ipopt]" time="0.014451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="reference_agreement[ipopt+fatrop]" time="0.006183">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="best_known[best_known]" time="0.044627">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=5.868e-01 (tolerance 5.0e-01) the first solve, in a fresh state (converged); median_s=5.327e-01 (tolerance 5.0e-01) 5 perturbed copies" type="check_failed">first_solve_s=5.868e-01 (tolerance 5.0e-01) the first solve, in a fresh state (converged); median_s=5.327e-01 (tolerance 5.0e-01) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="double_integrator.di-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="consistency[lbfgsb]" time="1.190977">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="consistency[ipopt]" time="0.009489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_paper[lbfgsb]" time="1.190977">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_ipopt[ipopt]" time="0.009489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="second_order[lbfgsb]" time="1.190977">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="second_order[ipopt]" time="0.009489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="reference_agreement[ipopt+fatrop]" time="0.001718">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="best_known[best_known]" time="0.002830">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=1.191e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=1.090e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">first_solve_s=1.191e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=1.090e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="double_integrator.di-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="consistency[lbfgsb]" time="0.527249">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="consistency[ipopt]" time="0.010536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_paper[lbfgsb]" time="0.527249">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_ipopt[ipopt]" time="0.010536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="second_order[lbfgsb]" time="0.527249">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="second_order[ipopt]" time="0.010536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="reference_agreement[ipopt+fatrop]" time="0.003691">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="global_convex[lbfgsb]" time="0.527249">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="global_convex[ipopt]" time="0.010536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="best_known[best_known]" time="0.006591">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="consistency[lbfgsb]" time="0.044299">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="consistency[ipopt]" time="0.008104">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_paper[lbfgsb]" time="0.044299">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_ipopt[ipopt]" time="0.008104">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="second_order[lbfgsb]" time="0.044299">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="second_order[ipopt]" time="0.008104">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="reference_agreement[ipopt+fatrop]" time="0.006678">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="best_known[best_known]" time="0.001586">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="consistency[lbfgsb]" time="0.110340">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="consistency[ipopt]" time="0.007340">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_paper[lbfgsb]" time="0.110340">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_ipopt[ipopt]" time="0.007340">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="second_order[lbfgsb]" time="0.110340">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="second_order[ipopt]" time="0.007340">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="reference_agreement[ipopt+fatrop]" time="0.001196">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="best_known[best_known]" time="0.006319">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="consistency[lbfgsb]" time="2.453938">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="consistency[ipopt]" time="0.008794">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_paper[lbfgsb]" time="2.453938">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_ipopt[ipopt]" time="0.008794">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="second_order[lbfgsb]" time="2.453938">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="second_order[ipopt]" time="0.008794">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="reference_agreement[ipopt+fatrop]" time="0.008486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="best_known[best_known]" time="0.029246">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=2.454e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)" type="check_failed">first_solve_s=2.454e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)</failure>
    </testcase>
    <testcase classname="double_integrator.di-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="consistency[lbfgsb]" time="0.045441">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="consistency[ipopt]" time="0.003216">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_paper[lbfgsb]" time="0.045441">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_ipopt[ipopt]" time="0.003216">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="second_order[lbfgsb]" time="0.045441">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="second_order[ipopt]" time="0.003216">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="reference_agreement[ipopt+fatrop]" time="0.000804">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="global_convex[lbfgsb]" time="0.045441">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="global_convex[ipopt]" time="0.003216">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="best_known[best_known]" time="0.001795">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="consistency[lbfgsb]" time="0.239464">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="consistency[ipopt]" time="0.004197">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_paper[lbfgsb]" time="0.239464">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_ipopt[ipopt]" time="0.004197">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="second_order[lbfgsb]" time="0.239464">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="second_order[ipopt]" time="0.004197">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="reference_agreement[ipopt+fatrop]" time="0.001737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="best_known[best_known]" time="0.002870">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="consistency[lbfgsb]" time="3.019286">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="consistency[ipopt]" time="0.007198">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_paper[lbfgsb]" time="3.019286">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_ipopt[ipopt]" time="0.007198">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="second_order[lbfgsb]" time="3.019286">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="second_order[ipopt]" time="0.007198">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="reference_agreement[ipopt+fatrop]" time="0.003566">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="best_known[best_known]" time="0.005991">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=3.019e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=2.069e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">first_solve_s=3.019e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=2.069e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="double_integrator.di-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="consistency[lbfgsb]" time="0.053882">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="consistency[ipopt]" time="0.003072">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_paper[lbfgsb]" time="0.053882">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_ipopt[ipopt]" time="0.003072">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="second_order[lbfgsb]" time="0.053882">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="second_order[ipopt]" time="0.003072">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="reference_agreement[ipopt+fatrop]" time="0.001024">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="best_known[best_known]" time="0.013810">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="consistency[lbfgsb]" time="0.218694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="consistency[ipopt]" time="0.007136">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_paper[lbfgsb]" time="0.218694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_ipopt[ipopt]" time="0.007136">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="second_order[lbfgsb]" time="0.218694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="second_order[ipopt]" time="0.007136">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="reference_agreement[ipopt+fatrop]" time="0.001331">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="best_known[best_known]" time="0.002014">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="consistency[lbfgsb]" time="0.187532">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="consistency[ipopt]" time="0.003652">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_paper[lbfgsb]" time="0.187532">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_ipopt[ipopt]" time="0.003652">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="second_order[lbfgsb]" time="0.187532">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="second_order[ipopt]" time="0.003652">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="reference_agreement[ipopt+fatrop]" time="0.001422">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="best_known[best_known]" time="0.025860">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="consistency[lbfgsb]" time="0.016300">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="consistency[ipopt]" time="0.008201">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_paper[lbfgsb]" time="0.016300">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_ipopt[ipopt]" time="0.008201">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="second_order[lbfgsb]" time="0.016300">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="second_order[ipopt]" time="0.008201">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="reference_agreement[ipopt+fatrop]" time="0.002890">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="best_known[best_known]" time="0.005434">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="consistency[lbfgsb]" time="0.069362">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="consistency[ipopt]" time="0.011604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_paper[lbfgsb]" time="0.069362">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_ipopt[ipopt]" time="0.011604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="second_order[lbfgsb]" time="0.069362">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="second_order[ipopt]" time="0.011604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="reference_agreement[ipopt+fatrop]" time="0.002615">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="best_known[best_known]" time="0.034602">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="consistency[lbfgsb]" time="0.009101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="consistency[ipopt]" time="0.006403">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_paper[lbfgsb]" time="0.009101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_ipopt[ipopt]" time="0.006403">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="second_order[lbfgsb]" time="0.009101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="second_order[ipopt]" time="0.006403">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="reference_agreement[ipopt+fatrop]" time="0.005138">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="best_known[best_known]" time="0.001694">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="consistency[lbfgsb]" time="0.004620">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="consistency[ipopt]" time="0.004040">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_paper[lbfgsb]" time="0.004620">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_ipopt[ipopt]" time="0.004040">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="second_order[lbfgsb]" time="0.004620">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="second_order[ipopt]" time="0.004040">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="reference_agreement[ipopt+fatrop]" time="0.001603">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="best_known[best_known]" time="0.002614">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="consistency[lbfgsb]" time="0.034312">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="consistency[ipopt]" time="0.014473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_paper[lbfgsb]" time="0.034312">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_ipopt[ipopt]" time="0.014473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="second_order[lbfgsb]" time="0.034312">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="second_order[ipopt]" time="0.014473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="reference_agreement[ipopt+fatrop]" time="0.005202">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="best_known[best_known]" time="0.008054">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="consistency[lbfgsb]" time="0.023910">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="consistency[ipopt]" time="0.007861">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_paper[lbfgsb]" time="0.023910">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_ipopt[ipopt]" time="0.007861">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="second_order[lbfgsb]" time="0.023910">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="second_order[ipopt]" time="0.007861">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="reference_agreement[ipopt+fatrop]" time="0.006097">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="best_known[best_known]" time="0.006247">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="consistency[lbfgsb]" time="0.008290">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="consistency[ipopt]" time="0.008936">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_paper[lbfgsb]" time="0.008290">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_ipopt[ipopt]" time="0.008936">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="second_order[lbfgsb]" time="0.008290">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="second_order[ipopt]" time="0.008936">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="reference_agreement[ipopt+fatrop]" time="0.001499">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="best_known[best_known]" time="0.002155">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="consistency[lbfgsb]" time="0.285695">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="consistency[ipopt]" time="0.008414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_paper[lbfgsb]" time="0.285695">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_ipopt[ipopt]" time="0.008414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="second_order[lbfgsb]" time="0.285695">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="second_order[ipopt]" time="0.008414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="reference_agreement[ipopt+fatrop]" time="0.007190">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="best_known[best_known]" time="0.002856">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="consistency[lbfgsb]" time="0.000603">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="consistency[ipopt]" time="0.004642">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_paper[lbfgsb]" time="0.000603">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_ipopt[ipopt]" time="0.004642">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="second_order[lbfgsb]" time="0.000603">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="second_order[ipopt]" time="0.004642">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="reference_agreement[ipopt+fatrop]" time="0.005906">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="best_known[best_known]" time="0.002006">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="consistency[lbfgsb]" time="3.366706">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="consistency[ipopt]" time="0.010489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_paper[lbfgsb]" time="3.366706">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_ipopt[ipopt]" time="0.010489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="second_order[lbfgsb]" time="3.366706">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="second_order[ipopt]" time="0.010489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="reference_agreement[ipopt+fatrop]" time="0.003144">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="best_known[best_known]" time="0.007671">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=3.367e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=2.180e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">first_solve_s=3.367e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=2.180e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="3d.3d-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="consistency[lbfgsb]" time="0.033182">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="consistency[ipopt]" time="0.007917">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_paper[lbfgsb]" time="0.033182">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_ipopt[ipopt]" time="0.007917">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="second_order[lbfgsb]" time="0.033182">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="second_order[ipopt]" time="0.007917">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="reference_agreement[ipopt+fatrop]" time="0.000913">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="best_known[best_known]" time="0.006327">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="consistency[lbfgsb]" time="0.008179">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="consistency[ipopt]" time="0.008615">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_paper[lbfgsb]" time="0.008179">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_ipopt[ipopt]" time="0.008615">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="second_order[lbfgsb]" time="0.008179">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="second_order[ipopt]" time="0.008615">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="reference_agreement[ipopt+fatrop]" time="0.001747">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="best_known[best_known]" time="0.002403">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="consistency[lbfgsb]" time="0.019326">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="consistency[ipopt]" time="0.007729">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_paper[lbfgsb]" time="0.019326">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_ipopt[ipopt]" time="0.007729">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="second_order[lbfgsb]" time="0.019326">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="second_order[ipopt]" time="0.007729">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="reference_agreement[ipopt+fatrop]" time="0.001094">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="best_known[best_known]" time="0.002044">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="consistency[lbfgsb]" time="0.460602">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="consistency[ipopt]" time="0.009838">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_paper[lbfgsb]" time="0.460602">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_ipopt[ipopt]" time="0.009838">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="second_order[lbfgsb]" time="0.460602">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="second_order[ipopt]" time="0.009838">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="reference_agreement[ipopt+fatrop]" time="0.002327">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="best_known[best_known]" time="0.007132">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="consistency[lbfgsb]" time="0.056194">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="consistency[ipopt]" time="0.011247">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_paper[lbfgsb]" time="0.056194">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_ipopt[ipopt]" time="0.011247">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="second_order[lbfgsb]" time="0.056194">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="second_order[ipopt]" time="0.011247">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="reference_agreement[ipopt+fatrop]" time="0.001079">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="best_known[best_known]" time="0.014469">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="consistency[lbfgsb]" time="0.110575">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="consistency[ipopt]" time="0.004728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_paper[lbfgsb]" time="0.110575">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_ipopt[ipopt]" time="0.004728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="second_order[lbfgsb]" time="0.110575">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="second_order[ipopt]" time="0.004728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="reference_agreement[ipopt+fatrop]" time="0.006411">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="best_known[best_known]" time="0.002877">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="consistency[lbfgsb]" time="0.010830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="consistency[ipopt]" time="0.002592">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_paper[lbfgsb]" time="0.010830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_ipopt[ipopt]" time="0.002592">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="second_order[lbfgsb]" time="0.010830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="second_order[ipopt]" time="0.002592">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="reference_agreement[ipopt+fatrop]" time="0.001116">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="best_known[best_known]" time="0.001985">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="consistency[lbfgsb]" time="0.167526">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="consistency[ipopt]" time="0.012706">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_paper[lbfgsb]" time="0.167526">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_ipopt[ipopt]" time="0.012706">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="second_order[lbfgsb]" time="0.167526">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="second_order[ipopt]" time="0.012706">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="reference_agreement[ipopt+fatrop]" time="0.003502">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="best_known[best_known]" time="0.006694">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="consistency[lbfgsb]" time="0.000678">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="consistency[ipopt]" time="0.007313">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_paper[lbfgsb]" time="0.000678">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_ipopt[ipopt]" time="0.007313">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="second_order[lbfgsb]" time="0.000678">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="second_order[ipopt]" time="0.007313">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="reference_agreement[ipopt+fatrop]" time="0.005155">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="best_known[best_known]" time="0.002210">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="consistency[lbfgsb]" time="0.206684">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="consistency[ipopt]" time="0.004307">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_paper[lbfgsb]" time="0.206684">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_ipopt[ipopt]" time="0.004307">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="second_order[lbfgsb]" time="0.206684">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="second_order[ipopt]" time="0.004307">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="reference_agreement[ipopt+fatrop]" time="0.003477">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="best_known[best_known]" time="0.006604">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="consistency[lbfgsb]" time="0.009995">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="consistency[ipopt]" time="0.007956">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_paper[lbfgsb]" time="0.009995">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_ipopt[ipopt]" time="0.007956">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="second_order[lbfgsb]" time="0.009995">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="second_order[ipopt]" time="0.007956">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="reference_agreement[ipopt+fatrop]" time="0.005068">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="best_known[best_known]" time="0.025563">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="consistency[lbfgsb]" time="0.431092">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="consistency[ipopt]" time="0.012363">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_paper[lbfgsb]" time="0.431092">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_ipopt[ipopt]" time="0.012363">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="second_order[lbfgsb]" time="0.431092">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="second_order[ipopt]" time="0.012363">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="reference_agreement[ipopt+fatrop]" time="0.003485">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="best_known[best_known]" time="0.006842">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="consistency[lbfgsb]" time="0.139052">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="consistency[ipopt]" time="0.013495">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_paper[lbfgsb]" time="0.139052">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_ipopt[ipopt]" time="0.013495">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="second_order[lbfgsb]" time="0.139052">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="second_order[ipopt]" time="0.013495">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="reference_agreement[ipopt+fatrop]" time="0.007032">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="best_known[best_known]" time="0.966111">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="consistency[lbfgsb]" time="0.253781">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="consistency[ipopt]" time="0.007004">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_paper[lbfgsb]" time="0.253781">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_ipopt[ipopt]" time="0.007004">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="second_order[lbfgsb]" time="0.253781">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="second_order[ipopt]" time="0.007004">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="reference_agreement[ipopt+fatrop]" time="0.005115">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="best_known[best_known]" time="0.200411">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="consistency[lbfgsb]" time="0.001250">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="consistency[ipopt]" time="0.014525">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_paper[lbfgsb]" time="0.001250">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_ipopt[ipopt]" time="0.014525">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="second_order[lbfgsb]" time="0.001250">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="second_order[ipopt]" time="0.014525">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="reference_agreement[ipopt+fatrop]" time="0.010625">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="best_known[best_known]" time="0.065472">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="consistency[lbfgsb]" time="0.112905">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="consistency[ipopt]" time="0.010353">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_paper[lbfgsb]" time="0.112905">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_ipopt[ipopt]" time="0.010353">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="second_order[lbfgsb]" time="0.112905">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="second_order[ipopt]" time="0.010353">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="reference_agreement[ipopt+fatrop]" time="0.007936">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="best_known[best_known]" time="0.039114">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_safety[lbfgsb]" time="0.001004">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_safety[ipopt]" time="0.003301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_timing[lbfgsb]" time="0.001004">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_timing[ipopt]" time="0.003301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_agreement[lbfgsb]" time="0.001004">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_gap[lbfgsb]" time="0.001004">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_safety[lbfgsb]" time="0.001375">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_safety[ipopt]" time="0.003143">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_timing[lbfgsb]" time="0.001375">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_timing[ipopt]" time="0.003143">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_agreement[lbfgsb]" time="0.001375">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_gap[lbfgsb]" time="0.001375">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_safety[lbfgsb]" time="0.001082">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_safety[ipopt]" time="0.003465">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_timing[lbfgsb]" time="0.001082">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_timing[ipopt]" time="0.003465">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_agreement[lbfgsb]" time="0.001082">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_gap[lbfgsb]" time="0.001082">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_safety[lbfgsb]" time="0.003170">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_safety[ipopt]" time="0.002957">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_timing[lbfgsb]" time="0.003170">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_timing[ipopt]" time="0.002957">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_agreement[lbfgsb]" time="0.003170">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_gap[lbfgsb]" time="0.003170">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_safety[lbfgsb]" time="0.000647">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_safety[ipopt]" time="0.006092">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_timing[lbfgsb]" time="0.000647">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_timing[ipopt]" time="0.006092">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_agreement[lbfgsb]" time="0.000647">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_gap[lbfgsb]" time="0.000647">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_safety[lbfgsb]" time="0.001932">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_safety[ipopt]" time="0.002612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_timing[lbfgsb]" time="0.001932">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_timing[ipopt]" time="0.002612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_agreement[lbfgsb]" time="0.001932">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_gap[lbfgsb]" time="0.001932">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_safety[lbfgsb]" time="0.007516">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_safety[ipopt]" time="0.007195">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_timing[lbfgsb]" time="0.007516">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_timing[ipopt]" time="0.007195">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_agreement[lbfgsb]" time="0.007516">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_gap[lbfgsb]" time="0.007516">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_safety[lbfgsb]" time="0.000688">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_safety[ipopt]" time="0.005199">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_timing[lbfgsb]" time="0.000688">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_timing[ipopt]" time="0.005199">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_agreement[lbfgsb]" time="0.000688">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_gap[lbfgsb]" time="0.000688">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_safety[lbfgsb]" time="0.000856">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_safety[ipopt]" time="0.002491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_timing[lbfgsb]" time="0.000856">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_timing[ipopt]" time="0.002491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_agreement[lbfgsb]" time="0.000856">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_gap[lbfgsb]" time="0.000856">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_safety[lbfgsb]" time="0.007363">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_safety[ipopt]" time="0.002834">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_timing[lbfgsb]" time="0.007363">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_timing[ipopt]" time="0.002834">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_agreement[lbfgsb]" time="0.007363">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_gap[lbfgsb]" time="0.007363">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_safety[lbfgsb]" time="0.000777">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_safety[ipopt]" time="0.006351">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_timing[lbfgsb]" time="0.000777">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_timing[ipopt]" time="0.006351">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_agreement[lbfgsb]" time="0.000777">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_gap[lbfgsb]" time="0.000777">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_safety[lbfgsb]" time="0.003259">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_safety[ipopt]" time="0.002860">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_timing[lbfgsb]" time="0.003259">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="step_max_s=9.919e-01 (tolerance 5.0e-01) real-time factor 1.98 of kappa T = 0.5 s" type="check_failed">step_max_s=9.919e-01 (tolerance 5.0e-01) real-time factor 1.98 of kappa T = 0.5 s</failure>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_timing[ipopt]" time="0.002860">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_agreement[lbfgsb]" time="0.003259">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_gap[lbfgsb]" time="0.003259">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_safety[lbfgsb]" time="0.012258">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_safety[ipopt]" time="0.007026">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_timing[lbfgsb]" time="0.012258">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_timing[ipopt]" time="0.007026">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_agreement[lbfgsb]" time="0.012258">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_gap[lbfgsb]" time="0.012258">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_safety[lbfgsb]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_safety[ipopt]" time="0.002707">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_timing[lbfgsb]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_timing[ipopt]" time="0.002707">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_agreement[lbfgsb]" time="0.000790">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_gap[lbfgsb]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_safety[lbfgsb]" time="0.103653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_safety[ipopt]" time="0.003933">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_timing[lbfgsb]" time="0.103653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="step_max_s=6.844e-01 (tolerance 5.0e-01) real-time factor 1.37 of kappa T = 0.5 s" type="check_failed">step_max_s=6.844e-01 (tolerance 5.0e-01) real-time factor 1.37 of kappa T = 0.5 s</failure>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_timing[ipopt]" time="0.003933">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_agreement[lbfgsb]" time="0.103653">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_gap[lbfgsb]" time="0.103653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_safety[lbfgsb]" time="0.006342">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_safety[ipopt]" time="0.007128">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_timing[lbfgsb]" time="0.006342">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_timing[ipopt]" time="0.007128">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_agreement[lbfgsb]" time="0.006342">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_gap[lbfgsb]" time="0.006342">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="consistency[lbfgsb]" time="0.182261">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="consistency[ipopt]" time="0.006616">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_paper[lbfgsb]" time="0.182261">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_ipopt[ipopt]" time="0.006616">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="second_order[lbfgsb]" time="0.182261">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="second_order[ipopt]" time="0.006616">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="reference_agreement[ipopt+fatrop]" time="0.001037">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="best_known[best_known]" time="0.005674">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="consistency[lbfgsb]" time="0.015118">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="consistency[ipopt]" time="0.002754">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_paper[lbfgsb]" time="0.015118">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_ipopt[ipopt]" time="0.002754">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="second_order[lbfgsb]" time="0.015118">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="second_order[ipopt]" time="0.002754">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="reference_agreement[ipopt+fatrop]" time="0.001414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="best_known[best_known]" time="0.001746">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="consistency[lbfgsb]" time="0.015318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="consistency[ipopt]" time="0.007129">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_paper[lbfgsb]" time="0.015318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_ipopt[ipopt]" time="0.007129">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="second_order[lbfgsb]" time="0.015318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="second_order[ipopt]" time="0.007129">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="reference_agreement[ipopt+fatrop]" time="0.002135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="best_known[best_known]" time="0.017130">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="consistency[lbfgsb]" time="0.088135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="consistency[ipopt]" time="0.007035">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_paper[lbfgsb]" time="0.088135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_ipopt[ipopt]" time="0.007035">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="second_order[lbfgsb]" time="0.088135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="second_order[ipopt]" time="0.007035">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="reference_agreement[ipopt+fatrop]" time="0.006578">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="best_known[best_known]" time="0.049672">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="consistency[lbfgsb]" time="1.526897">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="consistency[ipopt]" time="0.008473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_paper[lbfgsb]" time="1.526897">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_ipopt[ipopt]" time="0.008473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="second_order[lbfgsb]" time="1.526897">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="second_order[ipopt]" time="0.008473">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="reference_agreement[ipopt+fatrop]" time="0.001754">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="best_known[best_known]" time="0.040669">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=1.527e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)" type="check_failed">first_solve_s=1.527e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged)</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="consistency[lbfgsb]" time="0.106675">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="consistency[ipopt]" time="0.008897">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_paper[lbfgsb]" time="0.106675">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_ipopt[ipopt]" time="0.008897">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="second_order[lbfgsb]" time="0.106675">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="second_order[ipopt]" time="0.008897">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="reference_agreement[ipopt+fatrop]" time="0.006397">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="best_known[best_known]" time="0.001631">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="consistency[lbfgsb]" time="0.007718">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="consistency[ipopt]" time="0.003669">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_paper[lbfgsb]" time="0.007718">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_ipopt[ipopt]" time="0.003669">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="second_order[lbfgsb]" time="0.007718">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="second_order[ipopt]" time="0.003669">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="reference_agreement[ipopt+fatrop]" time="0.001419">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="best_known[best_known]" time="0.001800">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="consistency[lbfgsb]" time="0.025131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="consistency[ipopt]" time="0.007871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_paper[lbfgsb]" time="0.025131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_ipopt[ipopt]" time="0.007871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="second_order[lbfgsb]" time="0.025131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="second_order[ipopt]" time="0.007871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="reference_agreement[ipopt+fatrop]" time="0.006182">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="best_known[best_known]" time="0.026261">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="consistency[lbfgsb]" time="0.486846">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="consistency[ipopt]" time="0.015382">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_paper[lbfgsb]" time="0.486846">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_ipopt[ipopt]" time="0.015382">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="second_order[lbfgsb]" time="0.486846">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="second_order[ipopt]" time="0.015382">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="reference_agreement[ipopt+fatrop]" time="0.002252">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="best_known[best_known]" time="0.030415">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="consistency[lbfgsb]" time="0.005107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="consistency[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_paper[lbfgsb]" time="0.005107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_ipopt[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="second_order[lbfgsb]" time="0.005107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="second_order[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="reference_agreement[ipopt+fatrop]" time="0.001063">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="best_known[best_known]" time="0.001956">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="consistency[lbfgsb]" time="0.010022">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="consistency[ipopt]" time="0.002831">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_paper[lbfgsb]" time="0.010022">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_ipopt[ipopt]" time="0.002831">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="second_order[lbfgsb]" time="0.010022">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="second_order[ipopt]" time="0.002831">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="reference_agreement[ipopt+fatrop]" time="0.003338">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="best_known[best_known]" time="0.028660">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="consistency[lbfgsb]" time="0.010313">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="consistency[ipopt]" time="0.006240">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_paper[lbfgsb]" time="0.010313">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_ipopt[ipopt]" time="0.006240">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="second_order[lbfgsb]" time="0.010313">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="second_order[ipopt]" time="0.006240">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="reference_agreement[ipopt+fatrop]" time="0.003705">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="best_known[best_known]" time="0.028265">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="consistency[lbfgsb]" time="0.239235">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="consistency[ipopt]" time="0.003380">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_paper[lbfgsb]" time="0.239235">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_ipopt[ipopt]" time="0.003380">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="second_order[lbfgsb]" time="0.239235">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="second_order[ipopt]" time="0.003380">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="reference_agreement[ipopt+fatrop]" time="0.001338">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="best_known[best_known]" time="0.002277">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="median_s=2.173e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">median_s=2.173e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="consistency[lbfgsb]" time="4.169519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="consistency[ipopt]" time="0.007500">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_paper[lbfgsb]" time="4.169519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_ipopt[ipopt]" time="0.007500">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="second_order[lbfgsb]" time="4.169519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="second_order[ipopt]" time="0.007500">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="reference_agreement[ipopt+fatrop]" time="0.001462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="best_known[best_known]" time="0.051942">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=4.170e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=3.506e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">first_solve_s=4.170e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=3.506e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="consistency[lbfgsb]" time="0.043858">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="consistency[ipopt]" time="0.004113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_paper[lbfgsb]" time="0.043858">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_ipopt[ipopt]" time="0.004113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="second_order[lbfgsb]" time="0.043858">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="second_order[ipopt]" time="0.004113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="reference_agreement[ipopt+fatrop]" time="0.001681">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="best_known[best_known]" time="0.018019">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="consistency[lbfgsb]" time="0.010174">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="consistency[ipopt]" time="0.009643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_paper[lbfgsb]" time="0.010174">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_ipopt[ipopt]" time="0.009643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="second_order[lbfgsb]" time="0.010174">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="second_order[ipopt]" time="0.009643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="reference_agreement[ipopt+fatrop]" time="0.005633">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="best_known[best_known]" time="0.024212">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="consistency[lbfgsb]" time="0.133350">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="consistency[ipopt]" time="0.007818">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_paper[lbfgsb]" time="0.133350">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_ipopt[ipopt]" time="0.007818">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="second_order[lbfgsb]" time="0.133350">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="second_order[ipopt]" time="0.007818">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="reference_agreement[ipopt+fatrop]" time="0.001750">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="best_known[best_known]" time="0.001892">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="consistency[lbfgsb]" time="0.017519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="consistency[ipopt]" time="0.003518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_paper[lbfgsb]" time="0.017519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_ipopt[ipopt]" time="0.003518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="second_order[lbfgsb]" time="0.017519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="second_order[ipopt]" time="0.003518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="reference_agreement[ipopt+fatrop]" time="0.001341">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="best_known[best_known]" time="0.013337">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="consistency[lbfgsb]" time="0.009123">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="consistency[ipopt]" time="0.013748">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_paper[lbfgsb]" time="0.009123">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_ipopt[ipopt]" time="0.013748">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="second_order[lbfgsb]" time="0.009123">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="second_order[ipopt]" time="0.013748">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="reference_agreement[ipopt+fatrop]" time="0.004743">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="best_known[best_known]" time="0.119429">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="consistency[lbfgsb]" time="1.085245">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="consistency[ipopt]" time="0.014656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_paper[lbfgsb]" time="1.085245">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_ipopt[ipopt]" time="0.014656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="second_order[lbfgsb]" time="1.085245">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="second_order[ipopt]" time="0.014656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="reference_agreement[ipopt+fatrop]" time="0.002851">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="best_known[best_known]" time="0.033352">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=1.085e+00 (tolerance 5.0e-01) the first solve, in a fresh state (converged)" type="check_failed">first_solve_s=1.085e+00 (tolerance 5.0e-01) the first solve, in a fresh state (converged)</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="consistency[lbfgsb]" time="0.012912">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="consistency[ipopt]" time="0.006569">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_paper[lbfgsb]" time="0.012912">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_ipopt[ipopt]" time="0.006569">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="second_order[lbfgsb]" time="0.012912">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="second_order[ipopt]" time="0.006569">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="reference_agreement[ipopt+fatrop]" time="0.006665">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="best_known[best_known]" time="0.001490">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="consistency[lbfgsb]" time="0.016639">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="consistency[ipopt]" time="0.008031">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_paper[lbfgsb]" time="0.016639">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_ipopt[ipopt]" time="0.008031">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="second_order[lbfgsb]" time="0.016639">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="second_order[ipopt]" time="0.008031">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="reference_agreement[ipopt+fatrop]" time="0.003664">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="best_known[best_known]" time="0.022212">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="consistency[lbfgsb]" time="0.086372">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="consistency[ipopt]" time="0.006136">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_paper[lbfgsb]" time="0.086372">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_ipopt[ipopt]" time="0.006136">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="second_order[lbfgsb]" time="0.086372">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="second_order[ipopt]" time="0.006136">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="reference_agreement[ipopt+fatrop]" time="0.006988">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="best_known[best_known]" time="0.028368">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="consistency[lbfgsb]" time="0.177581">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="consistency[ipopt]" time="0.008487">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_paper[lbfgsb]" time="0.177581">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_ipopt[ipopt]" time="0.008487">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="second_order[lbfgsb]" time="0.177581">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="second_order[ipopt]" time="0.008487">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="reference_agreement[ipopt+fatrop]" time="0.004153">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="best_known[best_known]" time="0.051317">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="median_s=2.727e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">median_s=2.727e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="consistency[lbfgsb]" time="0.009438">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="consistency[ipopt]" time="0.018415">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_paper[lbfgsb]" time="0.009438">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_ipopt[ipopt]" time="0.018415">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="second_order[lbfgsb]" time="0.009438">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="second_order[ipopt]" time="0.018415">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="reference_agreement[ipopt+fatrop]" time="0.002579">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="best_known[best_known]" time="0.035736">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="consistency[lbfgsb]" time="0.206273">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="consistency[ipopt]" time="0.008423">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_paper[lbfgsb]" time="0.206273">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_ipopt[ipopt]" time="0.008423">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="second_order[lbfgsb]" time="0.206273">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="second_order[ipopt]" time="0.008423">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="reference_agreement[ipopt+fatrop]" time="0.003049">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="best_known[best_known]" time="0.005797">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="consistency[lbfgsb]" time="0.015960">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="consistency[ipopt]" time="0.010563">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_paper[lbfgsb]" time="0.015960">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_ipopt[ipopt]" time="0.010563">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="second_order[lbfgsb]" time="0.015960">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="second_order[ipopt]" time="0.010563">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="reference_agreement[ipopt+fatrop]" time="0.001188">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="best_known[best_known]" time="0.005955">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="consistency[lbfgsb]" time="0.305401">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="consistency[ipopt]" time="0.007191">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_paper[lbfgsb]" time="0.305401">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_ipopt[ipopt]" time="0.007191">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="second_order[lbfgsb]" time="0.305401">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="second_order[ipopt]" time="0.007191">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="reference_agreement[ipopt+fatrop]" time="0.001290">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="best_known[best_known]" time="0.002782">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="consistency[lbfgsb]" time="0.154112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="consistency[ipopt]" time="0.007451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_paper[lbfgsb]" time="0.154112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_ipopt[ipopt]" time="0.007451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="second_order[lbfgsb]" time="0.154112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="second_order[ipopt]" time="0.007451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="reference_agreement[ipopt+fatrop]" time="0.001937">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="best_known[best_known]" time="0.030981">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="consistency[lbfgsb]" time="0.476761">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="consistency[ipopt]" time="0.008491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_paper[lbfgsb]" time="0.476761">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_ipopt[ipopt]" time="0.008491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="second_order[lbfgsb]" time="0.476761">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="second_order[ipopt]" time="0.008491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="reference_agreement[ipopt+fatrop]" time="0.001316">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="best_known[best_known]" time="0.089999">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="consistency[lbfgsb]" time="0.199204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="consistency[ipopt]" time="0.002765">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_paper[lbfgsb]" time="0.199204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_ipopt[ipopt]" time="0.002765">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="second_order[lbfgsb]" time="0.199204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="second_order[ipopt]" time="0.002765">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="reference_agreement[ipopt+fatrop]" time="0.001241">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="best_known[best_known]" time="0.002402">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="median_s=1.770e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">median_s=1.770e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="consistency[lbfgsb]" time="2.715308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="consistency[ipopt]" time="0.010101">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_paper[lbfgsb]" time="2.715308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_ipopt[ipopt]" time="0.010101">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="second_order[lbfgsb]" time="2.715308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="second_order[ipopt]" time="0.010101">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="reference_agreement[ipopt+fatrop]" time="0.001644">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="best_known[best_known]" time="0.015778">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=2.715e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=2.237e+00 (tolerance 1.0e+00) 5 perturbed copies" type="check_failed">first_solve_s=2.715e+00 (tolerance 1.0e+00) the first solve, in a fresh state (converged); median_s=2.237e+00 (tolerance 1.0e+00) 5 perturbed copies</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="consistency[lbfgsb]" time="0.895381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="consistency[ipopt]" time="0.007606">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_paper[lbfgsb]" time="0.895381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_ipopt[ipopt]" time="0.007606">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="second_order[lbfgsb]" time="0.895381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="second_order[ipopt]" time="0.007606">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="reference_agreement[ipopt+fatrop]" time="0.003059">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="best_known[best_known]" time="0.004783">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="first_solve_s=8.954e-01 (tolerance 5.0e-01) the first solve, in a fresh state (converged)" type="check_failed">first_solve_s=8.954e-01 (tolerance 5.0e-01) the first solve, in a fresh state (converged)</failure>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="consistency[lbfgsb]" time="0.108121">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="consistency[ipopt]" time="0.003779">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_paper[lbfgsb]" time="0.108121">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_ipopt[ipopt]" time="0.003779">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="second_order[lbfgsb]" time="0.108121">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="second_order[ipopt]" time="0.003779">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="reference_agreement[ipopt+fatrop]" time="0.001694">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="best_known[best_known]" time="0.022793">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="consistency[lbfgsb]" time="0.868155">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="consistency[ipopt]" time="0.005404">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_paper[lbfgsb]" time="0.868155">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_ipopt[ipopt]" time="0.005404">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="second_order[lbfgsb]" time="0.868155">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="second_order[ipopt]" time="0.005404">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="reference_agreement[ipopt+fatrop]" time="0.001604">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="best_known[best_known]" time="0.028608">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="consistency[lbfgsb]" time="0.047521">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="consistency[ipopt]" time="0.002817">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_paper[lbfgsb]" time="0.047521">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_ipopt[ipopt]" time="0.002817">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="second_order[lbfgsb]" time="0.047521">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="second_order[ipopt]" time="0.002817">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="reference_agreement[ipopt+fatrop]" time="0.001092">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="best_known[best_known]" time="0.001743">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="optimality_gap[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="timing[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_safety[lbfgsb]" time="0.007341">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_safety[ipopt]" time="0.006285">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_timing[lbfgsb]" time="0.007341">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_timing[ipopt]" time="0.006285">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_agreement[lbfgsb]" time="0.007341">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_gap[lbfgsb]" time="0.007341">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_safety[lbfgsb]" time="0.001044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_safety[ipopt]" time="0.002324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_timing[lbfgsb]" time="0.001044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_timing[ipopt]" time="0.002324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_agreement[lbfgsb]" time="0.001044">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_gap[lbfgsb]" time="0.001044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="(suite).(suite)" name="gap_policy[lbfgsb]" time="0.000000">
      <properties>
        <property name="role" value="suite" />
        <property name="tolerances" value="share share_margin" />
      </properties>
    </testcase>
  </testsuite>
</testsuites>